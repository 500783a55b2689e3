// Retargeting a BVH motion onto the 24-joint SMPL humanoid: every mapped SMPL body takes the world
// orientation of its source joint, corrected once by the rest-pose alignment, so bone directions
// follow the source while bone lengths stay the humanoid's. Method: docs/motion-data.md.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "humanoid/bvh.hpp"
#include "humanoid/retarget_config.hpp"
#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

struct RetargetedMotion {
  std::string source;
  double frame_time = 0.0;  // s
  int frame_count = 0;
  std::vector<Vec3> root_position;   // per frame: Pelvis origin, world frame (Z up), m
  std::vector<Quat> root_rotation;   // per frame: Pelvis body frame in the world (free joint quaternion)
  // frame_count x 23: joints 1..23 in SMPL order, each the rotation of the body frame relative to
  // its rest frame in the parent body (what its x, y, z hinges must produce).
  std::vector<Quat> joint_rotation;
  // Figures of the mapping, for reports: root trajectory scale used, and per SMPL joint the
  // world-frame rest-pose alignment rotation (identity for joints without a single mapped child).
  double root_scale = 1.0;
  std::array<Quat, kSmplJointCount> rest_alignment{};
  Vec3 floor_slope{};  // (dz/dx, dz/dy) of the capture floor removed by Grounding::Plane

  std::span<const Quat> joints(int frame) const {
    return {joint_rotation.data() + static_cast<std::size_t>(frame) * (kSmplJointCount - 1), kSmplJointCount - 1};
  }
  SmplPose pose(const SmplSkeleton& skeleton, int frame) const;
};

// Throws MotionFileError (file = the motion's source) when the config names a joint the skeleton
// lacks, leaves the Pelvis unmapped, or keeps no frame.
RetargetedMotion retarget_bvh(const BvhMotion& motion, const SmplSkeleton& smpl, const RetargetConfig& config);

}  // namespace mpyr::humanoid
