// BVH (Biovision hierarchy) motion files: the in-memory skeleton + motion representation and the
// reader. Rotation convention, units and limits are documented in docs/motion-data.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "humanoid/motion_file_error.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

enum class BvhChannel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

const char* to_string(BvhChannel channel);
inline bool is_rotation(BvhChannel c) { return c >= BvhChannel::Xrotation; }
inline int channel_axis(BvhChannel c) { return static_cast<int>(c) % 3; }  // 0 x, 1 y, 2 z

struct BvhJoint {
  std::string name;
  int parent = -1;                   // index into BvhSkeleton::joints; -1 for a ROOT
  Vec3 offset{};                     // OFFSET: origin in the parent's frame (file units)
  std::vector<BvhChannel> channels;  // CHANNELS, in file order (each channel at most once)
  int channel_start = 0;             // index of channels[0] within one frame's values
};

// An "End Site": a named-less tip point fixed to a joint (its OFFSET in that joint's frame).
struct BvhEndSite {
  int joint = 0;
  Vec3 offset{};
};

struct BvhSkeleton {
  std::vector<BvhJoint> joints;  // pre-order (every parent index < own index); several ROOTs allowed
  std::vector<BvhEndSite> end_sites;
  int channel_count = 0;         // values per frame

  int find_joint(std::string_view name) const;  // -1 when absent
};

struct BvhMotion {
  std::string source;       // file name (for messages)
  BvhSkeleton skeleton;
  double frame_time = 0.0;  // seconds per frame
  int frame_count = 0;
  // frame_count x channel_count values, row-major; positions in file units, angles in degrees.
  std::vector<double> values;

  std::span<const double> frame(int f) const;
  std::span<double> frame(int f);
};

// Caps that keep hostile or broken input from exhausting memory or time. The reader also never
// reserves more values than the remaining bytes of the file could hold.
struct BvhLimits {
  std::size_t max_file_bytes = std::size_t{256} << 20;
  int max_joints = 1024;
  int max_depth = 256;
  std::int64_t max_frames = 10'000'000;
  std::int64_t max_values = 64'000'000;  // frames x channels (512 MB of doubles)
  std::size_t max_name_length = 256;
  double max_abs_value = 1e7;            // |offset| and |channel value|, file units or degrees
  double max_frame_time = 60.0;          // seconds
};

// Parses BVH text. `source_name` appears in every error message. Throws MotionFileError.
BvhMotion parse_bvh(std::string_view text, const std::string& source_name, const BvhLimits& limits = {});
// Reads and parses a file; a file that cannot be opened or read is a MotionFileError too.
BvhMotion load_bvh(const std::string& path, const BvhLimits& limits = {});

}  // namespace mpyr::humanoid
