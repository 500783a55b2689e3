// Tracking error metrics of the paper's tracking table, per env, between a simulated humanoid and
// its reference (MotionFrameBatch layout): global body position error (E_g-mpjpe), global body
// rotation error (E_g-rot), local joint rotation error (E_l-rot). Means over bodies.
#pragma once

#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

struct TrackingErrors {
  double global_position = 0.0;  // m, mean over the 24 bodies of |p - p_ref|
  double global_rotation = 0.0;  // rad, mean over the 24 bodies of the angle between world rotations
  double local_rotation = 0.0;   // rad, mean over the 23 joints of the angle between parent-relative rotations
};

TrackingErrors tracking_errors(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, int env);

}  // namespace mpyr::humanoid
