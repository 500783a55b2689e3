// SMPL -> BVH: the native frame makes every rest body frame the identity, so a BVH joint's local
// rotation is the body's rest rotation in its parent times its joint rotation.
#include "humanoid/smpl_bvh_export.hpp"

#include "humanoid/bvh_kinematics.hpp"

namespace mpyr::humanoid {

BvhMotion smpl_motion_to_bvh(const SmplSkeleton& skeleton, const RetargetedMotion& motion, double units_per_metre) {
  BvhMotion out;
  out.source = motion.source.empty() ? "smpl motion" : motion.source + " (SMPL humanoid)";
  std::array<int, kSmplJointCount> children{};
  for (int j = 1; j < kSmplJointCount; ++j) ++children[static_cast<std::size_t>(kSmplParents[static_cast<std::size_t>(j)])];
  for (std::size_t j = 0; j < kSmplJointCount; ++j) {
    BvhJoint joint;
    joint.name = kSmplJointNames[j];
    joint.parent = kSmplParents[j];
    if (j > 0)
      for (int a = 0; a < 3; ++a) joint.offset[a] = skeleton.offset[j][a] * units_per_metre;
    joint.channel_start = out.skeleton.channel_count;
    if (j == 0) joint.channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition};
    for (const BvhChannel c : {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}) joint.channels.push_back(c);
    out.skeleton.channel_count += static_cast<int>(joint.channels.size());
    if (j > 0 && children[j] == 0) out.skeleton.end_sites.push_back({static_cast<int>(j), {0.5 * joint.offset[0], 0.5 * joint.offset[1], 0.5 * joint.offset[2]}});
    out.skeleton.joints.push_back(std::move(joint));
  }
  out.frame_time = motion.frame_time;
  out.frame_count = motion.frame_count;
  out.values.assign(static_cast<std::size_t>(out.frame_count) * static_cast<std::size_t>(out.skeleton.channel_count), 0.0);
  const Quat from_world = quat_conjugate(skeleton.rest_quat[0]);
  for (int f = 0; f < motion.frame_count; ++f) {
    const auto fu = static_cast<std::size_t>(f);
    const std::span<double> frame = out.frame(f);
    const Vec3 root = quat_rotate(from_world, motion.root_position[fu]);
    for (std::size_t a = 0; a < 3; ++a) frame[a] = root[a] * units_per_metre;
    set_bvh_local_rotation(out.skeleton.joints[0], quat_multiply(from_world, motion.root_rotation[fu]), frame);
    const std::span<const Quat> joints = motion.joints(f);
    for (std::size_t j = 1; j < kSmplJointCount; ++j)
      set_bvh_local_rotation(out.skeleton.joints[j], quat_multiply(skeleton.rest_quat[j], joints[j - 1]), frame);
  }
  return out;
}

}  // namespace mpyr::humanoid
