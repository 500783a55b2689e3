// Forward kinematics and rotation access of BVH skeletons. Convention: a joint's rotation is its
// rotation channels composed left to right in channel order (R = R_c1 R_c2 R_c3, angles in degrees);
// its translation is OFFSET with every axis that has a position channel replaced by that channel.
#pragma once

#include <span>
#include <vector>

#include "humanoid/bvh.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

Quat bvh_local_rotation(const BvhJoint& joint, std::span<const double> frame);
Vec3 bvh_local_translation(const BvhJoint& joint, std::span<const double> frame);

// Global (file frame, file units) pose of one frame.
struct BvhGlobalPose {
  std::vector<Vec3> joint_position;
  std::vector<Quat> joint_rotation;
  std::vector<Vec3> end_site_position;  // parallel to BvhSkeleton::end_sites
};
BvhGlobalPose bvh_forward_kinematics(const BvhSkeleton& skeleton, std::span<const double> frame);

// The joint's rotation channel axes in channel order; throws std::invalid_argument unless the
// joint has exactly three rotation channels (otherwise not every rotation is expressible).
EulerAxes bvh_rotation_axes(const BvhJoint& joint);
// Writes `rotation` into the joint's rotation channels (degrees), in the joint's channel order.
void set_bvh_local_rotation(const BvhJoint& joint, const Quat& rotation, std::span<double> frame);

// The same motion with the rotation channels of every joint that has three of them re-expressed
// in `axes` order (position channels keep their values and come first in each joint).
BvhMotion bvh_with_rotation_order(const BvhMotion& motion, const EulerAxes& axes);

}  // namespace mpyr::humanoid
