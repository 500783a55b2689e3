// Shared fixtures of the motion-library tests: the SMPL humanoid model of assets/, the names of
// the bundled CMU clips, and each clip retargeted once per test process.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/mjcf_loader.hpp"
#include "humanoid/retarget.hpp"

namespace mpyr::humanoid::testing {

inline const engine::Model& humanoid_model() {
  static const engine::Model model = engine::load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  return model;
}
inline const SmplSkeleton& humanoid_skeleton() {
  static const SmplSkeleton skeleton = smpl_skeleton_from_model(humanoid_model());
  return skeleton;
}
inline const std::vector<std::string>& bundled_clip_names() {
  static const std::vector<std::string> names = {"07_01", "35_17", "16_07", "16_27", "115_02", "13_32",
                                                 "115_06", "10_06", "80_10", "83_66",  // the first ten
                                                 "09_03", "16_29", "16_51", "132_19", "16_33", "16_35", "16_53"};
  return names;
}
inline std::string bundled_clip_path(const std::string& name) {
  return std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/" + name + ".bvh";
}
inline const RetargetedMotion& retargeted_clip(const std::string& name) {
  static std::map<std::string, RetargetedMotion> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, retarget_bvh(load_bvh(bundled_clip_path(name)), humanoid_skeleton(), cmu_retarget_config())).first;
  return it->second;
}

}  // namespace mpyr::humanoid::testing
