// The root's heading (yaw) of a humanoid body-frame batch and vectors in its heading frame: the
// angle of the Pelvis x axis projected on the floor, as the tracking observations use it
// (humanoid/tracking.cpp).
#pragma once

#include <cmath>

#include "humanoid/motion_library.hpp"

namespace mpyr::rl {

struct RootHeading {
  double c = 1.0, s = 0.0;  // cos(yaw), sin(yaw); the identity for a vertical x axis
  RootHeading(const humanoid::MotionFrameBatch& humanoid, int env) {
    // the x axis of the rotation (w, x, y, z): (1 - 2 (y^2 + z^2), 2 (x y + w z), ...)
    const double w = humanoid.at(humanoid.body_rotation, 0, env),
                 x = humanoid.at(humanoid.body_rotation, 1, env),
                 y = humanoid.at(humanoid.body_rotation, 2, env),
                 z = humanoid.at(humanoid.body_rotation, 3, env);
    const double ax = 1.0 - 2.0 * (y * y + z * z), ay = 2.0 * (x * y + w * z);
    const double r = std::hypot(ax, ay);
    if (r > 0.0) c = ax / r, s = ay / r;
  }
  double yaw() const { return std::atan2(s, c); }
  // World horizontal vector (x, y) in the heading frame: Rz(-yaw) (x, y).
  void to_local(double x, double y, double& lx, double& ly) const {
    lx = c * x + s * y;
    ly = c * y - s * x;
  }
};

}  // namespace mpyr::rl
