// Body poses of reference frames (MotionFrameBatch, SMPL joint order) laid out per model body for
// trajectory files: env x body x (x y z qw qx qy qz); bodies that are not SMPL joints (the world)
// get the identity pose.
#pragma once

#include <span>

#include "engine/model.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

// out: frames.num_envs (or `envs` when smaller) x model.nbody() x 7 floats.
void trajectory_poses(const engine::Model& model, const HingeLayout& layout, const MotionFrameBatch& frames, int envs,
                      std::span<float> out);

}  // namespace mpyr::humanoid
