// Where the SMPL humanoid's degrees of freedom live in the engine Model: the body of each SMPL
// joint, the free root's qpos/qvel addresses and, per joint, its x, y, z hinges (qpos, dof,
// actuator and range). Built once by name and checked, so nothing else assumes the MJCF order.
#pragma once

#include <array>

#include "engine/model.hpp"
#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

constexpr int kHingeCount = 3 * (kSmplJointCount - 1);  // 69: joints 1..23, hinges x, y, z each

// Hinge h = 3 * (joint - 1) + axis, axis 0 = x, 1 = y, 2 = z (the MJCF order within a body).
struct HingeLayout {
  std::array<int, kSmplJointCount> body{};  // model body of each SMPL joint
  int root_qpos = 0;                        // free joint: position (3) then quaternion (4)
  int root_dof = 0;                         // free joint: linear (world) then angular (body axes)
  std::array<int, kHingeCount> qpos{}, dof{}, actuator{};  // actuator -1 when the hinge has none
  std::array<double, kHingeCount> range_lower{}, range_upper{};  // rad (+-inf when unlimited)

  // Throws std::invalid_argument naming the model file and the body or joint that does not fit
  // (missing SMPL body, root without a free joint, a body without exactly hinges x, y, z).
  static HingeLayout build(const engine::Model& model);
};

}  // namespace mpyr::humanoid
