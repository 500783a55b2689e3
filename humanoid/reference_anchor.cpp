// Re-anchoring a reference batch env: heading from the Pelvis rotation, the turn and shift.
#include "humanoid/reference_anchor.hpp"

#include <cmath>

#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

double root_heading(const MotionFrameBatch& frames, int env) {
  // the x axis of the Pelvis rotation (w, x, y, z): (1 - 2 (y^2 + z^2), 2 (x y + w z), ..)
  const double w = frames.at(frames.body_rotation, 0, env),
               x = frames.at(frames.body_rotation, 1, env),
               y = frames.at(frames.body_rotation, 2, env),
               z = frames.at(frames.body_rotation, 3, env);
  const double ax = 1.0 - 2.0 * (y * y + z * z), ay = 2.0 * (x * y + w * z);
  return std::hypot(ax, ay) > 0.0 ? std::atan2(ay, ax) : 0.0;
}

HorizontalAnchor anchor_onto(const MotionFrameBatch& reference, int reference_env,
                             const MotionFrameBatch& humanoid, int env) {
  HorizontalAnchor anchor;
  anchor.yaw = root_heading(humanoid, env) - root_heading(reference, reference_env);
  anchor.from_x = reference.at(reference.body_position, 0, reference_env);
  anchor.from_y = reference.at(reference.body_position, 1, reference_env);
  anchor.to_x = humanoid.at(humanoid.body_position, 0, env);
  anchor.to_y = humanoid.at(humanoid.body_position, 1, env);
  return anchor;
}

void apply_anchor(const HorizontalAnchor& anchor, MotionFrameBatch& frames, int env) {
  const double c = std::cos(anchor.yaw), s = std::sin(anchor.yaw);
  const double half_c = std::cos(0.5 * anchor.yaw), half_s = std::sin(0.5 * anchor.yaw);
  const auto turn = [&](MotionFrameBatch::Field& field, int body, double shift_x, double shift_y,
                        double to_x, double to_y) {
    double& x = frames.at(field, 3 * body, env);
    double& y = frames.at(field, 3 * body + 1, env);
    const double dx = x - shift_x, dy = y - shift_y;
    x = c * dx - s * dy + to_x;
    y = s * dx + c * dy + to_y;
  };
  for (int b = 0; b < kSmplJointCount; ++b) {
    turn(frames.body_position, b, anchor.from_x, anchor.from_y, anchor.to_x, anchor.to_y);
    turn(frames.body_linear_velocity, b, 0.0, 0.0, 0.0, 0.0);
    turn(frames.body_angular_velocity, b, 0.0, 0.0, 0.0, 0.0);
    // qz q with qz = (cos(yaw / 2), 0, 0, sin(yaw / 2))
    double* q[4];
    for (int k = 0; k < 4; ++k) q[k] = &frames.at(frames.body_rotation, 4 * b + k, env);
    const double w = *q[0], x = *q[1], y = *q[2], z = *q[3];
    *q[0] = half_c * w - half_s * z;
    *q[1] = half_c * x - half_s * y;
    *q[2] = half_c * y + half_s * x;
    *q[3] = half_c * z + half_s * w;
  }
}

}  // namespace mpyr::humanoid
