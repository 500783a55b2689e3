// The one exception type of every motion-file reader (BVH, .npy, .npz): the message names the
// file, the line (text formats) or the entry/byte (binary formats), and what was expected.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace mpyr::humanoid {

class MotionFileError : public std::runtime_error {
 public:
  // line 0 means "no line" (binary formats put their location into the detail).
  MotionFileError(std::string file, long line, const std::string& detail);

  const std::string& file() const { return file_; }
  long line() const { return line_; }

 private:
  std::string file_;
  long line_;
};

// A printable, bounded rendering of untrusted input for error messages: quoted, at most
// `max_chars` characters, control and non-ASCII bytes as \xNN; "end of file" when empty.
std::string quote_input(std::string_view text, std::size_t max_chars = 40);

}  // namespace mpyr::humanoid
