// BVH forward kinematics: walks the pre-ordered joints once, parent before child.
#include "humanoid/bvh_kinematics.hpp"

#include <numbers>
#include <stdexcept>

namespace mpyr::humanoid {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

Quat bvh_local_rotation(const BvhJoint& joint, std::span<const double> frame) {
  Quat rotation = quat_identity();
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    const BvhChannel channel = joint.channels[c];
    if (!is_rotation(channel)) continue;
    const double angle = frame[static_cast<std::size_t>(joint.channel_start) + c] * kDegToRad;
    rotation = quat_multiply(rotation, quat_from_axis_rotation(channel_axis(channel), angle));
  }
  return rotation;
}

Vec3 bvh_local_translation(const BvhJoint& joint, std::span<const double> frame) {
  Vec3 translation = joint.offset;
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    const BvhChannel channel = joint.channels[c];
    if (is_rotation(channel)) continue;
    translation[channel_axis(channel)] = frame[static_cast<std::size_t>(joint.channel_start) + c];
  }
  return translation;
}

BvhGlobalPose bvh_forward_kinematics(const BvhSkeleton& skeleton, std::span<const double> frame) {
  if (frame.size() != static_cast<std::size_t>(skeleton.channel_count))
    throw std::invalid_argument("bvh_forward_kinematics: frame has " + std::to_string(frame.size()) +
                                " values, skeleton has " + std::to_string(skeleton.channel_count) + " channels");
  BvhGlobalPose pose;
  const std::size_t n = skeleton.joints.size();
  pose.joint_position.resize(n);
  pose.joint_rotation.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = skeleton.joints[j];
    const Vec3 translation = bvh_local_translation(joint, frame);
    const Quat rotation = bvh_local_rotation(joint, frame);
    if (joint.parent < 0) {
      pose.joint_position[j] = translation;
      pose.joint_rotation[j] = rotation;
    } else {
      const auto parent = static_cast<std::size_t>(joint.parent);
      const Vec3 offset_world = quat_rotate(pose.joint_rotation[parent], translation);
      for (int a = 0; a < 3; ++a) pose.joint_position[j][a] = pose.joint_position[parent][a] + offset_world[a];
      pose.joint_rotation[j] = quat_normalized(quat_multiply(pose.joint_rotation[parent], rotation));
    }
  }
  for (const BvhEndSite& site : skeleton.end_sites) {
    const auto joint = static_cast<std::size_t>(site.joint);
    const Vec3 offset_world = quat_rotate(pose.joint_rotation[joint], site.offset);
    Vec3 position;
    for (int a = 0; a < 3; ++a) position[a] = pose.joint_position[joint][a] + offset_world[a];
    pose.end_site_position.push_back(position);
  }
  return pose;
}

EulerAxes bvh_rotation_axes(const BvhJoint& joint) {
  EulerAxes axes{};
  int count = 0;
  for (const BvhChannel channel : joint.channels) {
    if (!is_rotation(channel)) continue;
    if (count < 3) axes[count] = channel_axis(channel);
    ++count;
  }
  if (count != 3 || !is_valid_euler_axes(axes))
    throw std::invalid_argument("joint '" + joint.name + "' needs exactly three distinct rotation channels, has " +
                                std::to_string(count));
  return axes;
}

void set_bvh_local_rotation(const BvhJoint& joint, const Quat& rotation, std::span<double> frame) {
  const Vec3 angles = quat_to_euler(bvh_rotation_axes(joint), rotation);
  int next = 0;
  for (std::size_t c = 0; c < joint.channels.size(); ++c)
    if (is_rotation(joint.channels[c]))
      frame[static_cast<std::size_t>(joint.channel_start) + c] = angles[next++] / kDegToRad;
}

BvhMotion bvh_with_rotation_order(const BvhMotion& motion, const EulerAxes& axes) {
  if (!is_valid_euler_axes(axes)) throw std::invalid_argument("bvh_with_rotation_order: axes must be a permutation of x, y, z");
  BvhMotion result = motion;
  for (std::size_t j = 0; j < motion.skeleton.joints.size(); ++j) {
    const BvhJoint& source = motion.skeleton.joints[j];
    int rotations = 0;
    for (const BvhChannel channel : source.channels) rotations += is_rotation(channel) ? 1 : 0;
    if (rotations != 3) continue;
    BvhJoint& target = result.skeleton.joints[j];
    target.channels.clear();
    for (const BvhChannel channel : source.channels)
      if (!is_rotation(channel)) target.channels.push_back(channel);
    for (const int axis : axes) target.channels.push_back(static_cast<BvhChannel>(3 + axis));
    for (int f = 0; f < motion.frame_count; ++f) {
      const std::span<const double> in = motion.frame(f);
      const std::span<double> out = result.frame(f);
      std::size_t slot = static_cast<std::size_t>(target.channel_start);
      for (std::size_t c = 0; c < source.channels.size(); ++c)
        if (!is_rotation(source.channels[c])) out[slot++] = in[static_cast<std::size_t>(source.channel_start) + c];
      set_bvh_local_rotation(target, bvh_local_rotation(source, in), out);
    }
  }
  return result;
}

}  // namespace mpyr::humanoid
