// Rotation-based retargeting: source global orientations, changed to the world basis, times a
// constant per-joint rest alignment; root trajectory scaled by leg length, recentred and grounded.
#include "humanoid/retarget.hpp"

#include <algorithm>
#include <cmath>

#include "humanoid/bvh_kinematics.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Source frame -> SMPL native frame (Y up, facing +z, left +x): rows are the source's left, up
// and forward directions.
Quat source_to_native(const RetargetConfig& config) {
  const Vec3 left = cross(config.up, config.forward);
  return quat_from_matrix({left[0], left[1], left[2], config.up[0], config.up[1], config.up[2], config.forward[0],
                           config.forward[1], config.forward[2]});
}

}  // namespace

SmplPose RetargetedMotion::pose(const SmplSkeleton& skeleton, int frame) const {
  const auto f = static_cast<std::size_t>(frame);
  return smpl_forward_kinematics(skeleton, root_position[f], root_rotation[f], joints(frame));
}

RetargetedMotion retarget_bvh(const BvhMotion& motion, const SmplSkeleton& smpl, const RetargetConfig& config) {
  const auto fail = [&](const std::string& detail) { throw MotionFileError(motion.source, 0, "retargeting: " + detail); };
  std::array<int, kSmplJointCount> source{};
  for (std::size_t j = 0; j < kSmplJointCount; ++j) {
    source[j] = -1;
    if (config.source_joint[j].empty()) continue;
    source[j] = motion.skeleton.find_joint(config.source_joint[j]);
    if (source[j] < 0)
      fail("expected a joint '" + config.source_joint[j] + "' (mapped to SMPL '" + kSmplJointNames[j] +
           "' by the retarget config), found none in the skeleton");
  }
  if (source[0] < 0) fail("expected the SMPL Pelvis to be mapped to a source joint, found it unmapped");
  if (config.first_frame >= motion.frame_count)
    fail("expected frames after first_frame " + std::to_string(config.first_frame) + ", found " +
         std::to_string(motion.frame_count) + " frames");

  // Change of basis source -> world: source -> SMPL native frame, then the Pelvis rest frame.
  const Quat to_world = quat_multiply(smpl.rest_quat[0], source_to_native(config));
  const Quat from_world = quat_conjugate(to_world);

  // Rest poses: the source with every channel zero, the humanoid with every joint at rest.
  const std::vector<double> zeros(static_cast<std::size_t>(motion.skeleton.channel_count), 0.0);
  const BvhGlobalPose source_rest = bvh_forward_kinematics(motion.skeleton, zeros);
  const std::vector<Quat> identity(kSmplJointCount - 1, quat_identity());
  const SmplPose smpl_rest = smpl_forward_kinematics(smpl, {0, 0, 0}, smpl.rest_quat[0], identity);

  RetargetedMotion out;
  out.source = motion.source;
  out.frame_time = motion.frame_time;
  out.frame_count = motion.frame_count - config.first_frame;

  // Rest alignment: for a body with exactly one child, the smallest rotation that turns the
  // humanoid's rest bone onto the source's rest bone (both in world axes). Bodies with several
  // children (Pelvis, Chest) or none keep the source orientation unchanged: a best fit over their
  // children would tilt the pelvis by differences in hip placement rather than in pose.
  std::array<int, kSmplJointCount> child_count{}, only_child{};
  for (int j = 1; j < kSmplJointCount; ++j) {
    const auto parent = static_cast<std::size_t>(kSmplParents[static_cast<std::size_t>(j)]);
    ++child_count[parent];
    only_child[parent] = j;
  }
  for (std::size_t j = 0; j < kSmplJointCount; ++j) {
    out.rest_alignment[j] = quat_identity();
    const auto c = static_cast<std::size_t>(only_child[j]);
    if (j == 0 || child_count[j] != 1 || source[j] < 0 || source[c] < 0) continue;
    const Vec3 smpl_bone = sub(smpl_rest.position[c], smpl_rest.position[j]);
    const Vec3 source_bone = quat_rotate(to_world, sub(source_rest.joint_position[static_cast<std::size_t>(source[c])],
                                                       source_rest.joint_position[static_cast<std::size_t>(source[j])]));
    if (norm(smpl_bone) > 1e-9 && norm(source_bone) > 1e-9 * std::max(1.0, 1.0 / config.unit_scale))
      out.rest_alignment[j] = quat_between_directions(smpl_bone, source_bone);
  }

  // Root scale: humanoid leg length over source leg length (hip-knee-ankle, both sides averaged).
  out.root_scale = config.root_scale > 0.0 ? config.root_scale : 1.0;
  if (config.root_scale <= 0.0) {
    double smpl_leg = 0.0, source_leg = 0.0;
    bool complete = true;
    for (const std::array<std::size_t, 3> leg : {std::array<std::size_t, 3>{1, 2, 3}, std::array<std::size_t, 3>{5, 6, 7}}) {
      for (int k = 0; k < 2; ++k) {
        const std::size_t a = leg[static_cast<std::size_t>(k)], b = leg[static_cast<std::size_t>(k + 1)];
        if (source[a] < 0 || source[b] < 0) {
          complete = false;
          continue;
        }
        smpl_leg += norm(sub(smpl_rest.position[b], smpl_rest.position[a]));
        source_leg += config.unit_scale * norm(sub(source_rest.joint_position[static_cast<std::size_t>(source[b])],
                                                   source_rest.joint_position[static_cast<std::size_t>(source[a])]));
      }
    }
    if (complete && source_leg > 1e-9) out.root_scale = smpl_leg / source_leg;
  }
  const double position_scale = config.unit_scale * out.root_scale;

  out.root_position.resize(static_cast<std::size_t>(out.frame_count));
  out.root_rotation.resize(static_cast<std::size_t>(out.frame_count));
  out.joint_rotation.resize(static_cast<std::size_t>(out.frame_count) * (kSmplJointCount - 1));
  const auto root_source = static_cast<std::size_t>(source[0]);
  // Foot points compared between source and humanoid: the ankle and toe joints. Like is compared
  // with like: the source has no sole (its End Sites are toe tips), the humanoid no toe tips.
  std::vector<std::size_t> foot_joints;
  for (const std::size_t foot : {3, 4, 7, 8})
    if (source[foot] >= 0) foot_joints.push_back(foot);
  const bool match_feet = config.match_feet && !foot_joints.empty();
  for (int t = 0; t < out.frame_count; ++t) {
    const auto tu = static_cast<std::size_t>(t);
    const BvhGlobalPose pose = bvh_forward_kinematics(motion.skeleton, motion.frame(config.first_frame + t));
    std::array<Quat, kSmplJointCount> world{};
    for (std::size_t j = 0; j < kSmplJointCount; ++j) {
      const int parent = kSmplParents[j];
      if (source[j] >= 0) {
        // The source orientation written in world axes, applied to the aligned humanoid rest frame.
        const Quat source_world =
            quat_multiply(quat_multiply(to_world, pose.joint_rotation[static_cast<std::size_t>(source[j])]), from_world);
        world[j] = quat_normalized(quat_multiply(quat_multiply(source_world, out.rest_alignment[j]), smpl_rest.rotation[j]));
      } else {
        world[j] = quat_multiply(world[static_cast<std::size_t>(parent)], smpl.rest_quat[j]);
      }
      if (parent < 0) continue;
      const Quat parent_rest = quat_multiply(world[static_cast<std::size_t>(parent)], smpl.rest_quat[j]);
      out.joint_rotation[tu * (kSmplJointCount - 1) + j - 1] = quat_normalized(quat_multiply(quat_conjugate(parent_rest), world[j]));
    }
    out.root_rotation[tu] = world[0];
    const Vec3 root = quat_rotate(to_world, pose.joint_position[root_source]);
    out.root_position[tu] = {root[0] * position_scale, root[1] * position_scale, root[2] * position_scale};
    if (match_feet) {
      const SmplPose smpl_pose = out.pose(smpl, t);
      double source_foot = 1e300, smpl_foot = 1e300;
      for (const std::size_t j : foot_joints) {
        const Vec3 p = quat_rotate(to_world, pose.joint_position[static_cast<std::size_t>(source[j])]);
        source_foot = std::min(source_foot, p[2] * position_scale);
        smpl_foot = std::min(smpl_foot, smpl_pose.position[j][2]);
      }
      out.root_position[tu][2] += source_foot - smpl_foot;
    }
  }

  if (config.recentre) {
    const Vec3 start = out.root_position[0];
    for (Vec3& p : out.root_position) {
      p[0] -= start[0];
      p[1] -= start[1];
    }
  }
  out.floor_slope = ground_motion(out, smpl, config.ground);
  return out;
}

}  // namespace mpyr::humanoid
