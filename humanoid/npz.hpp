// AMASS motion files (.npz: a zip of .npy arrays): SMPL / SMPL-H / SMPL-X axis-angle `poses`,
// root `trans`, `mocap_framerate` and optional `betas`. Layout and units in docs/motion-data.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "humanoid/motion_file_error.hpp"
#include "humanoid/npy.hpp"
#include "humanoid/zip_reader.hpp"

namespace mpyr::humanoid {

struct AmassMotion {
  std::string source;
  int frame_count = 0;
  // Values per frame of `poses`: 72 (SMPL, 24 joints), 156 (SMPL-H, 52) or 165 (SMPL-X, 55).
  int pose_width = 0;
  // frame_count x pose_width: one axis-angle vector (rad) per joint, root (pelvis) first, in the
  // SMPL joint order; the first 22 joints are the same body joints in all three models.
  std::vector<double> poses;
  std::vector<double> trans;     // frame_count x 3: root translation (m), AMASS world frame (Z up)
  double mocap_framerate = 0.0;  // frames per second
  std::vector<double> betas;     // body shape coefficients; empty when the file has none
  bool has_gender = false;       // the file has a `gender` member (never decoded)

  int joint_count() const { return pose_width / 3; }
};

struct NpzLimits {
  std::uint64_t max_file_bytes = std::uint64_t{1} << 30;
  std::uint64_t max_entry_bytes = std::uint64_t{1} << 30;
  std::int64_t max_frames = 10'000'000;
};

// Arrays of an .npz archive by key, as np.load names them: "poses" is the member "poses.npy" (or a
// member literally named "poses"). A missing key is a MotionFileError listing the members.
bool has_npz_array(const ZipArchive& archive, std::string_view key);
NpyArray read_npz_array(const ZipArchive& archive, std::string_view key, const NpzLimits& limits = {});

// Throws MotionFileError naming the file, the entry and what was expected.
AmassMotion parse_amass_npz(std::vector<unsigned char> bytes, const std::string& source, const NpzLimits& limits = {});
AmassMotion load_amass_npz(const std::string& path, const NpzLimits& limits = {});

}  // namespace mpyr::humanoid
