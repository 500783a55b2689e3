// Tracking error metrics.
#include "humanoid/tracking_metrics.hpp"

#include <cmath>

#include "humanoid/rotation.hpp"
#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

namespace {
Quat body_quat(const MotionFrameBatch& b, int body, int env) {
  return {b.at(b.body_rotation, 4 * body, env), b.at(b.body_rotation, 4 * body + 1, env),
          b.at(b.body_rotation, 4 * body + 2, env), b.at(b.body_rotation, 4 * body + 3, env)};
}
}  // namespace

TrackingErrors tracking_errors(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, int env) {
  TrackingErrors out;
  for (int body = 0; body < kSmplJointCount; ++body) {
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double d = humanoid.at(humanoid.body_position, 3 * body + axis, env) -
                       reference.at(reference.body_position, 3 * body + axis, env);
      squared += d * d;
    }
    out.global_position += std::sqrt(squared);
    const Quat q = body_quat(humanoid, body, env), r = body_quat(reference, body, env);
    out.global_rotation += quat_angle_between(q, r);
    if (body > 0) {
      const int parent = kSmplParents[static_cast<size_t>(body)];
      const Quat local_q = quat_multiply(quat_conjugate(body_quat(humanoid, parent, env)), q);
      const Quat local_r = quat_multiply(quat_conjugate(body_quat(reference, parent, env)), r);
      out.local_rotation += quat_angle_between(local_q, local_r);
    }
  }
  out.global_position /= kSmplJointCount;
  out.global_rotation /= kSmplJointCount;
  out.local_rotation /= kSmplJointCount - 1;
  return out;
}

}  // namespace mpyr::humanoid
