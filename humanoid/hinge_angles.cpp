// Hinge decomposition and unwrapping. Only 2 pi shifts are used for continuity, not the second
// Euler branch (a + pi, pi - b, c + pi): that branch puts b outside [-pi/2, pi/2], where no hinge
// of the SMPL humanoid has range, so it would only trade a jump for a joint-limit violation.
#include "humanoid/hinge_angles.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mpyr::humanoid {

namespace {
constexpr EulerAxes kXyz = {0, 1, 2};
}

Vec3 hinge_angles_from_rotation(const Quat& local_rotation) { return quat_to_euler(kXyz, local_rotation); }

Quat rotation_from_hinge_angles(const Vec3& angles) { return euler_to_quat(kXyz, angles); }

Vec3 unwrap_angles(const Vec3& angles, const Vec3& previous) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  Vec3 out = angles;
  for (std::size_t k = 0; k < 3; ++k) out[k] = angles[k] - two_pi * std::round((angles[k] - previous[k]) / two_pi);
  return out;
}

std::vector<double> hinge_angle_track(std::span<const Quat> joint_rotations, int frame_count) {
  constexpr int joints = kSmplJointCount - 1;
  if (frame_count < 0 || joint_rotations.size() != static_cast<std::size_t>(frame_count) * joints)
    throw std::invalid_argument("hinge_angle_track: expected " + std::to_string(frame_count) + " x 23 rotations, found " +
                                std::to_string(joint_rotations.size()));
  std::vector<double> track(static_cast<std::size_t>(frame_count) * kHingeCount);
  for (int f = 0; f < frame_count; ++f)
    for (int j = 0; j < joints; ++j) {
      const std::size_t at = static_cast<std::size_t>(f) * kHingeCount + static_cast<std::size_t>(3 * j);
      Vec3 angles = hinge_angles_from_rotation(joint_rotations[static_cast<std::size_t>(f * joints + j)]);
      if (f > 0) angles = unwrap_angles(angles, {track[at - kHingeCount], track[at - kHingeCount + 1], track[at - kHingeCount + 2]});
      for (std::size_t k = 0; k < 3; ++k) track[at + k] = angles[k];
    }
  return track;
}

}  // namespace mpyr::humanoid
