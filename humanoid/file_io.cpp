// read_file_bytes and InputFile: the size comes from seeking to the end, then sized reads.
#include "humanoid/file_io.hpp"

#include <cerrno>
#include <cstring>

#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

InputFile::InputFile(const std::string& path, std::uint64_t max_bytes)
    : path_(path), file_(path, std::ios::binary | std::ios::ate) {
  if (!file_) throw MotionFileError(path, 0, std::string("expected a readable file, found: ") + std::strerror(errno));
  const std::streamoff size = file_.tellg();
  if (size < 0) throw MotionFileError(path, 0, "expected a regular file whose size can be read, found none");
  if (static_cast<std::uint64_t>(size) > max_bytes)
    throw MotionFileError(path, 0, "expected at most " + std::to_string(max_bytes) + " bytes, found " + std::to_string(size));
  size_ = static_cast<std::uint64_t>(size);
  file_.seekg(0);
}

void InputFile::read(void* out, std::size_t n) {
  if (!file_.read(static_cast<char*>(out), static_cast<std::streamsize>(n)))
    throw MotionFileError(path_, 0, "expected " + std::to_string(size_) + " readable bytes, found fewer");
}

std::vector<unsigned char> read_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  InputFile file(path, max_bytes);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(file.size()));
  file.read(bytes.data(), bytes.size());
  return bytes;
}

}  // namespace mpyr::humanoid
