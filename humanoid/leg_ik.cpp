// Stance-foot leg IK. The knee turns about its x hinge axis (not the normal of the thigh-shin
// plane): a rotation Rx(d) applied on the left of the knee's local rotation Rx(a) Ry(b) Rz(c) is
// Rx(a + d) Ry(b) Rz(c), so the knee's y and z hinges, whose MJCF ranges are only +-5.6 deg, keep
// exactly the angles retargeting gave them. The hip then takes the smallest rotation from the
// hip-ankle direction to the hip-target direction, which carries the knee's swivel plane along
// with the least change. Every change is to local quaternions; hinge decomposition stays exact.
#include "humanoid/leg_ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mpyr::humanoid {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Quat& local_rotation(RetargetedMotion& motion, int frame, int joint) {
  return motion.joint_rotation[static_cast<std::size_t>(frame) * (kSmplJointCount - 1) + static_cast<std::size_t>(joint - 1)];
}

double wrap_pi(double a) {
  constexpr double two_pi = 2 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0) a += two_pi;
  return a - std::numbers::pi;
}

// Per foot-frame vertical correction (m, positive = down) for a contact mask: the foot's height on
// contact frames above the tolerance or below the floor, faded linearly over blend_frames outside contact phases
// (interpolated across a gap short enough to be within reach of both phases), never more than
// would put the foot below the floor; a foot below the floor anywhere is raised onto it.
std::vector<double> corrections(const std::vector<double>& height, const std::vector<bool>& contact, const LegIkOptions& options) {
  const int n = static_cast<int>(height.size());
  const int blend = std::max(options.blend_frames, 0);
  std::vector<double> c(height.size(), 0.0);
  const auto at_contact = [&](int f) {
    const double h = height[static_cast<std::size_t>(f)];
    return h > options.tolerance || h < 0 ? h : 0.0;  // below the floor is always corrected
  };
  for (int f = 0; f < n; ++f)
    if (contact[static_cast<std::size_t>(f)]) c[static_cast<std::size_t>(f)] = at_contact(f);
  int previous = -1;
  for (int f = 0; f < n; ++f) {
    if (contact[static_cast<std::size_t>(f)]) {
      previous = f;
      continue;
    }
    int next = f + 1;
    while (next < n && !contact[static_cast<std::size_t>(next)]) ++next;
    const int dp = previous >= 0 ? f - previous : n + blend, dn = next < n ? next - f : n + blend;
    const auto fade = [&](int d) { return std::max(0.0, 1.0 - static_cast<double>(d) / (blend + 1)); };
    double value = 0.0;
    if (dp <= blend && dn <= blend) {
      const double t = static_cast<double>(dp) / (dp + dn);
      value = (1 - t) * c[static_cast<std::size_t>(previous)] + t * c[static_cast<std::size_t>(next)];
    } else if (dp <= blend) {
      value = fade(dp) * c[static_cast<std::size_t>(previous)];
    } else if (dn <= blend) {
      value = fade(dn) * c[static_cast<std::size_t>(next)];
    }
    // Never below the floor: a blend never pushes a foot through it, and a foot the root drop put
    // below it (or that was already) comes up to it.
    c[static_cast<std::size_t>(f)] = std::min(value, height[static_cast<std::size_t>(f)]);
  }
  return c;
}

// The leg of `side` in `pose`: where it is, and how far hip-ankle reaches as the knee turns about
// its x hinge axis with its y and z hinges as they are.
struct Leg {
  Vec3 hip{}, knee{}, ankle{}, thigh{}, shin{}, axis{};
  double base = 0, P = 0, Q = 0, amplitude = 0, reach_max = 0, reach_min = 0;
};

Leg leg_of(const SmplPose& pose, const SmplSkeleton& smpl, int side) {
  const auto hip = static_cast<std::size_t>(side == 0 ? 1 : 5);
  Leg leg;
  leg.hip = pose.position[hip];
  leg.knee = pose.position[hip + 1];
  leg.ankle = pose.position[hip + 2];
  leg.thigh = sub(leg.knee, leg.hip);
  leg.shin = sub(leg.ankle, leg.knee);
  // The knee's x hinge axis in the world: the x column of the knee's rest frame in the thigh.
  leg.axis = quat_rotate(quat_multiply(pose.rotation[hip], smpl.rest_quat[hip + 1]), {1, 0, 0});
  const Vec3 shin_along = scale(leg.axis, dot(leg.axis, leg.shin));
  const Vec3 shin_across = sub(leg.shin, shin_along);
  // |thigh + R(d) shin|^2 = base + 2 (P cos d + Q sin d): the hip-ankle distance over knee angle d.
  leg.base = dot(leg.thigh, leg.thigh) + dot(leg.shin, leg.shin) + 2 * dot(leg.thigh, shin_along);
  leg.P = dot(leg.thigh, shin_across);
  leg.Q = dot(leg.thigh, cross(leg.axis, shin_across));
  leg.amplitude = std::hypot(leg.P, leg.Q);
  leg.reach_max = std::sqrt(std::max(leg.base + 2 * leg.amplitude, 0.0));
  leg.reach_min = std::sqrt(std::max(leg.base - 2 * leg.amplitude, 0.0));
  return leg;
}

double horizontal_squared(const Vec3& a, const Vec3& b) { return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]); }

// Running maximum under a tent: out[f] = max over g of value[g] (1 - |f - g| / (width + 1)), so
// out >= value everywhere and changes by at most max(value) / (width + 1) per frame.
std::vector<double> tent_max(const std::vector<double>& value, int width) {
  const int n = static_cast<int>(value.size());
  std::vector<double> out(value);
  for (int g = 0; g < n; ++g) {
    const double v = value[static_cast<std::size_t>(g)];
    if (v <= 0) continue;
    for (int f = std::max(g - width, 0); f <= std::min(g + width, n - 1); ++f) {
      const double w = 1.0 - static_cast<double>(std::abs(f - g)) / (width + 1);
      out[static_cast<std::size_t>(f)] = std::max(out[static_cast<std::size_t>(f)], w * v);
    }
  }
  return out;
}

}  // namespace

double move_foot_vertically(RetargetedMotion& motion, const SmplSkeleton& smpl, int frame, int side, double drop) {
  const int hip = side == 0 ? 1 : 5, knee = hip + 1, ankle = hip + 2;
  const SmplPose pose = motion.pose(smpl, frame);
  const Leg leg = leg_of(pose, smpl, side);
  const Vec3 wanted = {leg.ankle[0], leg.ankle[1], leg.ankle[2] - drop};
  if (leg.amplitude < 1e-12) return std::abs(drop);  // a shin along the hinge axis cannot change the reach

  // Clamp the target along the vertical through the ankle (not toward the hip), so a leg that
  // cannot reach the floor still keeps the foot's horizontal position: no skating is added.
  Vec3 target = wanted;
  const double horizontal2 = horizontal_squared(wanted, leg.hip);
  const double below = leg.hip[2] - leg.ankle[2] >= 0 ? 1.0 : -1.0;  // which side of the hip the ankle stays on
  const double distance = std::sqrt(horizontal2 + (leg.hip[2] - wanted[2]) * (leg.hip[2] - wanted[2]));
  if (distance > leg.reach_max) {
    if (horizontal2 >= leg.reach_max * leg.reach_max) return std::abs(drop);
    target[2] = leg.hip[2] - below * std::sqrt(leg.reach_max * leg.reach_max - horizontal2);
  } else if (distance < leg.reach_min && leg.reach_min * leg.reach_min > horizontal2) {
    target[2] = leg.hip[2] - below * std::sqrt(leg.reach_min * leg.reach_min - horizontal2);
  }
  const Vec3 to_target = sub(target, leg.hip);
  const double reach = std::sqrt(dot(to_target, to_target));

  // Knee angle: P cos d + Q sin d = (reach^2 - base) / 2, the root nearest the current angle d = 0.
  const double psi = std::atan2(leg.Q, leg.P);
  const double spread = std::acos(std::clamp((reach * reach - leg.base) / (2 * leg.amplitude), -1.0, 1.0));
  const double d1 = wrap_pi(psi + spread), d2 = wrap_pi(psi - spread);
  const double knee_turn = std::abs(d1) <= std::abs(d2) ? d1 : d2;
  const Quat knee_delta = quat_from_rotation_vector(scale(leg.axis, knee_turn));

  const Vec3 reached = add(leg.thigh, quat_rotate(knee_delta, leg.shin));
  const Quat hip_delta = quat_between_directions(reached, to_target);

  const auto uh = static_cast<std::size_t>(hip), uk = static_cast<std::size_t>(knee), ua = static_cast<std::size_t>(ankle);
  const Quat hip_world = quat_normalized(quat_multiply(hip_delta, pose.rotation[uh]));
  const Quat knee_world = quat_normalized(quat_multiply(hip_delta, quat_multiply(knee_delta, pose.rotation[uk])));
  const Quat& ankle_world = pose.rotation[ua];  // unchanged: the foot keeps its world orientation
  const auto local_of = [&](const Quat& parent_world, int joint, const Quat& world) {
    return quat_normalized(
        quat_multiply(quat_conjugate(quat_multiply(parent_world, smpl.rest_quat[static_cast<std::size_t>(joint)])), world));
  };
  local_rotation(motion, frame, hip) = local_of(pose.rotation[0], hip, hip_world);
  local_rotation(motion, frame, knee) = local_of(hip_world, knee, knee_world);
  local_rotation(motion, frame, ankle) = local_of(knee_world, ankle, ankle_world);
  return std::sqrt(dot(sub(target, wanted), sub(target, wanted)));
}

LegIkReport pin_stance_feet_ik(RetargetedMotion& motion, const SmplSkeleton& smpl, const LegIkOptions& options) {
  LegIkReport report;
  const int n = motion.frame_count;
  if (n == 0) return report;
  const auto un = static_cast<std::size_t>(n);
  const RetargetedMotion original = motion;
  std::vector<SmplPose> poses;
  poses.reserve(un);
  std::array<std::vector<double>, 2> height;
  for (auto& h : height) h.resize(un);
  for (int f = 0; f < n; ++f) {
    poses.push_back(original.pose(smpl, f));
    for (std::size_t side = 0; side < 2; ++side)
      height[side][static_cast<std::size_t>(f)] = lowest_foot_height(smpl, poses.back(), static_cast<int>(side));
  }
  std::array<std::vector<bool>, 2> contact;
  for (auto& c : contact) c.assign(un, false);
  auto detected = detect_foot_contacts(original, smpl, options.contacts);
  const int passes = std::max(options.max_passes, 1);
  for (report.passes = 1;; ++report.passes) {
    for (std::size_t f = 0; f < un; ++f)
      for (std::size_t side = 0; side < 2; ++side)
        if (detected[f][side]) contact[side][f] = true;
    motion = original;

    // Root drop where a stance leg, even straight, cannot reach the floor below its ankle: the
    // hip must come down until it can (the other stance foot then goes below the floor and is
    // raised by its own knee). Spread by a tent so the root height has no pops either.
    std::vector<double> need(un, 0.0);
    if (options.lower_root)
      for (std::size_t f = 0; f < un; ++f)
        for (std::size_t side = 0; side < 2; ++side) {
          if (!contact[side][f]) continue;
          const Leg leg = leg_of(poses[f], smpl, static_cast<int>(side));
          const double reach2 = leg.reach_max * leg.reach_max, horizontal2 = horizontal_squared(leg.ankle, leg.hip);
          if (horizontal2 >= reach2) continue;  // no hip height reaches; left to the report
          const double target_z = leg.ankle[2] - height[side][f];
          need[f] = std::max(need[f], leg.hip[2] - target_z - std::sqrt(reach2 - horizontal2));
        }
    const std::vector<double> root_drop = tent_max(need, std::max(options.root_blend_frames, 0));
    std::array<std::vector<double>, 2> lowered = height;
    report.max_root_drop = 0.0;
    for (std::size_t f = 0; f < un; ++f) {
      motion.root_position[f][2] -= root_drop[f];
      report.max_root_drop = std::max(report.max_root_drop, root_drop[f]);
      for (std::size_t side = 0; side < 2; ++side) lowered[side][f] -= root_drop[f];
    }

    report.corrected_foot_frames = 0;
    report.max_correction = 0.0;
    for (std::size_t side = 0; side < 2; ++side) {
      const std::vector<double> correction = corrections(lowered[side], contact[side], options);
      for (int f = 0; f < n; ++f) {
        const double drop = correction[static_cast<std::size_t>(f)];
        if (std::abs(drop) < 1e-9) continue;  // rounding of feet pinning already put on z = 0
        move_foot_vertically(motion, smpl, f, static_cast<int>(side), drop);
        ++report.corrected_foot_frames;
        report.max_correction = std::max(report.max_correction, std::abs(drop));
      }
    }
    // Lowered feet next to a contact phase may now pass the contact rule themselves; a foot-frame
    // the quality report calls a contact must have been solved as one.
    detected = detect_foot_contacts(motion, smpl, options.contacts);
    bool grew = false;
    for (std::size_t f = 0; f < un; ++f)
      for (std::size_t side = 0; side < 2; ++side) grew = grew || (detected[f][side] && !contact[side][f]);
    if (!grew || report.passes == passes) break;
  }
  for (int f = 0; f < n; ++f) {
    const SmplPose pose = motion.pose(smpl, f);
    for (std::size_t side = 0; side < 2; ++side)
      if (detected[static_cast<std::size_t>(f)][side]) {
        ++report.contact_foot_frames;
        report.max_residual = std::max(report.max_residual, std::abs(lowest_foot_height(smpl, pose, static_cast<int>(side))));
      }
  }
  return report;
}

}  // namespace mpyr::humanoid
