// Quality figures from the library's own per-frame body frames (the engine's kinematics), so the
// report measures what the tracking controller will be asked to follow.
#include "humanoid/motion_quality.hpp"

#include <algorithm>
#include <cmath>

namespace mpyr::humanoid {

namespace {

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(std::min(p * static_cast<double>(values.size()), static_cast<double>(values.size() - 1)));
  return values[index];
}

SmplPose pose_at(const MotionLibrary::Frames& fr, std::size_t f) {
  SmplPose pose;
  for (std::size_t b = 0; b < kSmplJointCount; ++b) {
    for (std::size_t k = 0; k < 3; ++k) pose.position[b][k] = fr.body_position[(f * kSmplJointCount + b) * 3 + k];
    for (std::size_t k = 0; k < 4; ++k) pose.rotation[b][k] = fr.body_rotation[(f * kSmplJointCount + b) * 4 + k];
  }
  return pose;
}

}  // namespace

double lowest_geom_height(const engine::Model& model, const HingeLayout& layout, const double* body_position,
                          const double* body_rotation, int* lowest_body) {
  double lowest = 1e300;
  for (std::size_t j = 0; j < kSmplJointCount; ++j) {
    const double before = lowest;
    const auto b = static_cast<std::size_t>(layout.body[j]);
    const Vec3 p = {body_position[3 * j], body_position[3 * j + 1], body_position[3 * j + 2]};
    const Quat q = {body_rotation[4 * j], body_rotation[4 * j + 1], body_rotation[4 * j + 2], body_rotation[4 * j + 3]};
    for (int g = model.body_geom_start[b]; g < model.body_geom_start[b] + model.body_geom_count[b]; ++g) {
      const auto gu = static_cast<std::size_t>(g);
      const Quat gq = quat_multiply(q, model.geom_quat[gu]);
      const double z0 = p[2] + quat_rotate(q, model.geom_pos[gu])[2];
      const auto& s = model.geom_size[gu];
      switch (model.geom_type[gu]) {
        case engine::GeomType::Sphere:
          lowest = std::min(lowest, z0 - s[0]);
          break;
        case engine::GeomType::Capsule: {
          const double dz = quat_rotate(gq, {0, 0, s[1]})[2];
          lowest = std::min(lowest, z0 - std::abs(dz) - s[0]);
          break;
        }
        case engine::GeomType::Box: {
          // The lowest corner: each half axis contributes the magnitude of its world z component.
          double extent = 0.0;
          for (int a = 0; a < 3; ++a) {
            Vec3 axis{0, 0, 0};
            axis[static_cast<std::size_t>(a)] = s[static_cast<std::size_t>(a)];
            extent += std::abs(quat_rotate(gq, axis)[2]);
          }
          lowest = std::min(lowest, z0 - extent);
          break;
        }
        case engine::GeomType::Plane:
          break;
      }
    }
    if (lowest < before && lowest_body) *lowest_body = static_cast<int>(j);
  }
  return lowest;
}

ClipQuality clip_quality(const MotionLibrary& library, int clip, const engine::Model& model, const FootContactOptions& options) {
  const MotionLibrary::Frames& fr = library.frames(clip);
  const SmplSkeleton smpl = smpl_skeleton_from_model(model);
  const HingeLayout layout = HingeLayout::build(model);
  ClipQuality q;
  q.name = fr.clip.name;
  q.frames = fr.clip.frame_count;
  q.duration = fr.clip.duration();
  const auto n = static_cast<std::size_t>(q.frames);

  // Contacts by the same rule as pinning, on a RetargetedMotion-free path: heights and speeds here.
  std::vector<SmplPose> poses;
  for (std::size_t f = 0; f < n; ++f) poses.push_back(pose_at(fr, f));
  const auto speed_of = [&](std::size_t f, std::size_t joint) {
    const std::size_t f0 = f == 0 ? 0 : f - 1, f1 = std::min(f + 1, n - 1);
    if (f1 == f0) return 0.0;
    const auto& a = poses[f0].position[joint];
    const auto& b = poses[f1].position[joint];
    return std::hypot(b[0] - a[0], b[1] - a[1]) * fr.clip.fps / static_cast<double>(f1 - f0);
  };
  std::vector<double> contact_heights, skate_speeds;
  int contact_count = 0, within = 0;
  q.lowest_point = 1e300;
  for (std::size_t f = 0; f < n; ++f) {
    for (int side = 0; side < 2; ++side) {
      const std::size_t ankle = side == 0 ? 3 : 7;
      const double height = lowest_foot_height(smpl, poses[f], side);
      const double speed = std::min(speed_of(f, ankle), speed_of(f, ankle + 1));
      if (height <= options.max_height && speed <= options.max_speed) {
        ++contact_count;
        contact_heights.push_back(height);
        within += height <= 0.02;
        q.contact_height_max = std::max(q.contact_height_max, height);
        skate_speeds.push_back(speed);
      }
    }
    int body = 0;
    const double low =
        lowest_geom_height(model, layout, &fr.body_position[f * kSmplJointCount * 3], &fr.body_rotation[f * kSmplJointCount * 4], &body);
    if (low < q.lowest_point) {
      q.lowest_point = low;
      q.lowest_frame = static_cast<int>(f);
      q.lowest_body = kSmplJointNames[static_cast<std::size_t>(body)];
    }
    for (std::size_t j = 1; j < kSmplJointCount; ++j) {
      const auto parent = static_cast<std::size_t>(kSmplParents[j]);
      const auto& a = poses[f].position[parent];
      const auto& b = poses[f].position[j];
      const auto& o = smpl.offset[j];
      const double error = std::abs(std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]) - std::hypot(o[0], o[1], o[2]));
      q.bone_length_error_max = std::max(q.bone_length_error_max, error);
    }
  }
  q.contact_fraction = n ? contact_count / (2.0 * static_cast<double>(n)) : 0.0;
  q.contact_within_2cm = contact_count ? within / static_cast<double>(contact_count) : 1.0;
  q.contact_height_p95 = percentile(contact_heights, 0.95);
  double skate_sum = 0.0;
  for (double s : skate_speeds) skate_sum += s;
  q.skate_mean = skate_speeds.empty() ? 0.0 : skate_sum / static_cast<double>(skate_speeds.size());
  q.skate_p95 = percentile(skate_speeds, 0.95);

  long violations = 0;
  for (std::size_t f = 0; f < n; ++f)
    for (std::size_t h = 0; h < kHingeCount; ++h) {
      const double a = fr.clip.hinge_angle[f * kHingeCount + h];
      const double beyond = std::max(layout.range_lower[h] - a, a - layout.range_upper[h]);
      if (beyond > 0) {
        ++violations;
        if (beyond > q.range_violation_max) {
          q.range_violation_max = beyond;
          const int joint = model.dof_joint[static_cast<std::size_t>(layout.dof[h])];
          q.range_violation_worst = model.joint_name[static_cast<std::size_t>(joint)];
        }
      }
    }
  q.range_violation_fraction = n ? violations / (static_cast<double>(n) * kHingeCount) : 0.0;

  const auto local_rotation = [&](std::size_t f, std::size_t j) {
    const double* r = &fr.body_rotation[(f * kSmplJointCount + j) * 4];
    const Quat q_body = {r[0], r[1], r[2], r[3]};
    if (kSmplParents[j] < 0) return q_body;
    const double* p = &fr.body_rotation[(f * kSmplJointCount + static_cast<std::size_t>(kSmplParents[j])) * 4];
    return quat_multiply(quat_conjugate({p[0], p[1], p[2], p[3]}), q_body);
  };
  for (std::size_t f = 0; f + 1 < n; ++f)
    for (std::size_t j = 0; j < kSmplJointCount; ++j) {
      const Quat a = local_rotation(f, j), b = local_rotation(f + 1, j);
      const double dot = std::min(1.0, std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]));
      const double angle = 2.0 * std::acos(dot);
      if (angle > kRotationJumpThreshold) ++q.rotation_jumps;
      if (angle > q.rotation_jump_max) {
        q.rotation_jump_max = angle;
        q.rotation_jump_frame = static_cast<int>(f);
        q.rotation_jump_body = kSmplJointNames[j];
      }
    }
  return q;
}

}  // namespace mpyr::humanoid
