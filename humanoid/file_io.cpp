// read_file_bytes: one sized read; the size comes from seeking to the end.
#include "humanoid/file_io.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

std::vector<unsigned char> read_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw MotionFileError(path, 0, std::string("expected a readable file, found: ") + std::strerror(errno));
  const std::streamoff size = file.tellg();
  if (size < 0) throw MotionFileError(path, 0, "expected a regular file whose size can be read, found none");
  if (static_cast<std::uint64_t>(size) > max_bytes)
    throw MotionFileError(path, 0, "expected at most " + std::to_string(max_bytes) + " bytes, found " + std::to_string(size));
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  file.seekg(0);
  if (!file.read(reinterpret_cast<char*>(bytes.data()), size))
    throw MotionFileError(path, 0, "expected " + std::to_string(size) + " readable bytes, found fewer");
  return bytes;
}

}  // namespace mpyr::humanoid
