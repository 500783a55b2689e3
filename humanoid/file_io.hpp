// Whole-file reading for the motion importers, with a size cap checked before allocating and
// failures reported as MotionFileError naming the path; and the same checks for a file read
// piece by piece (InputFile), with the same messages.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace mpyr::humanoid {

std::vector<unsigned char> read_file_bytes(const std::string& path, std::uint64_t max_bytes);

// An open file of at most max_bytes, read front to back.
class InputFile {
 public:
  InputFile(const std::string& path, std::uint64_t max_bytes);
  std::uint64_t size() const { return size_; }
  // The next n bytes; throws MotionFileError when the file ends or fails first.
  void read(void* out, std::size_t n);

 private:
  std::string path_;
  std::ifstream file_;
  std::uint64_t size_ = 0;
};

}  // namespace mpyr::humanoid
