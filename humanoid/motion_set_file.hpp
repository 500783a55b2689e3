// The motion-set file: a versioned, checksummed binary container of MotionClips (layout in
// docs/motion-data.md). Readers reject foreign, truncated, corrupt or inconsistent files with a
// MotionFileError naming the file and the problem; writers replace the file atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "humanoid/motion_clip.hpp"

namespace mpyr::humanoid {

constexpr std::uint32_t kMotionSetVersion = 1;

std::vector<unsigned char> encode_motion_set(const MotionSet& set);
// `source` names the bytes in error messages.
MotionSet decode_motion_set(const std::vector<unsigned char>& bytes, const std::string& source);

// Writes to a temporary file beside `path` and renames it over `path`, so readers never see a
// half-written set. Throws MotionFileError naming the path.
void save_motion_set(const std::string& path, const MotionSet& set);
MotionSet load_motion_set(const std::string& path);

// FNV-1a 64 of a byte range (the file's checksum).
std::uint64_t fnv1a64(const unsigned char* data, std::size_t size);

}  // namespace mpyr::humanoid
