// The SMPL humanoid and the CMU motion library bundled with the repository, as the rl tests load
// them (paths from MPYR_SOURCE_DIR, which every test target defines).
#pragma once

#include <memory>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "humanoid/motion_library.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::rl::testing_assets {

inline engine::Model bundled_humanoid() {
  return engine::load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
}

inline std::shared_ptr<const humanoid::MotionLibrary> bundled_motions(const engine::Model& model) {
  return std::make_shared<const humanoid::MotionLibrary>(
      humanoid::load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), model);
}

}  // namespace mpyr::rl::testing_assets
