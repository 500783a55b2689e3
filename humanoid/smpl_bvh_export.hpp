// BVH export of any SMPL humanoid motion (a retargeted clip or a simulated rollout written into a
// RetargetedMotion), so it opens in Blender or any animation tool.
#pragma once

#include "humanoid/bvh.hpp"
#include "humanoid/retarget.hpp"
#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

// 24 joints named like the bodies, offsets from the model, written in the humanoid's native frame
// (Y up, facing +z, the usual BVH orientation: the world's Z-up frame turned back by the Pelvis
// rest rotation). Lengths in `units_per_metre` (100: centimetres); leaf joints get an End Site
// half as long as their incoming bone. Channels: root X Y Z position + Z Y X rotation, joints Z Y X.
BvhMotion smpl_motion_to_bvh(const SmplSkeleton& skeleton, const RetargetedMotion& motion, double units_per_metre = 100.0);

}  // namespace mpyr::humanoid
