// MotionFileError: formats "<file>:<line>: <detail>" so editors and terminals can jump to the spot.
#include "humanoid/motion_file_error.hpp"

#include <cstdio>

namespace mpyr::humanoid {

namespace {
std::string format_message(const std::string& file, long line, const std::string& detail) {
  // Built with append(): GCC 12 reports a false -Wrestrict on `":" + std::to_string(line)`.
  std::string message = file;
  if (line > 0) {
    message.append(":");
    message.append(std::to_string(line));
  }
  message.append(": ");
  message.append(detail);
  return message;
}
}  // namespace

MotionFileError::MotionFileError(std::string file, long line, const std::string& detail)
    : std::runtime_error(format_message(file, line, detail)), file_(std::move(file)), line_(line) {}

std::string quote_input(std::string_view text, std::size_t max_chars) {
  if (text.empty()) return "end of file";
  std::string out = "'";
  const std::size_t shown = text.size() < max_chars ? text.size() : max_chars;
  for (std::size_t i = 0; i < shown; ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      out += static_cast<char>(byte);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      out += escaped;
    }
  }
  if (shown < text.size()) out += "...";
  return out + "'";
}

}  // namespace mpyr::humanoid
