// Whole-file reading for the motion importers, with a size cap checked before allocating and
// failures reported as MotionFileError naming the path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mpyr::humanoid {

std::vector<unsigned char> read_file_bytes(const std::string& path, std::uint64_t max_bytes);

}  // namespace mpyr::humanoid
