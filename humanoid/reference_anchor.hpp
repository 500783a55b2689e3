// Re-anchoring a reference: a rigid motion of the world about the vertical (a turn by `yaw` and a
// horizontal shift; heights untouched) that puts a clip's root where the humanoid stands and
// facing where it faces, so that a clip can be tracked from wherever the humanoid is (the
// interpolation and transition probes, pyramid/latent_interpolation.hpp and latent_transition.hpp).
// Heading as the tracking observations read it: the angle of the Pelvis x axis on the floor.
#pragma once

#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

// p -> Rz(yaw) (p - from) + to for positions (x, y only), Rz(yaw) v for linear and angular
// velocities, q -> qz(yaw) q for body rotations; hinge angles and velocities are local and stay.
struct HorizontalAnchor {
  double yaw = 0.0;  // rad, about world z
  double from_x = 0.0, from_y = 0.0;
  double to_x = 0.0, to_y = 0.0;
  bool identity() const { return yaw == 0.0 && from_x == 0.0 && from_y == 0.0 && to_x == 0.0 && to_y == 0.0; }
  bool operator==(const HorizontalAnchor&) const = default;
};

// Heading (rad, in (-pi, pi]) of the Pelvis of env `env`; 0 for a vertical Pelvis x axis.
double root_heading(const MotionFrameBatch& frames, int env);

// The anchor that takes the Pelvis of env reference_env of `reference` (its floor position and
// heading) onto that of env `env` of `humanoid`.
HorizontalAnchor anchor_onto(const MotionFrameBatch& reference, int reference_env,
                             const MotionFrameBatch& humanoid, int env);

// Applies `anchor` to env `env` of `frames`.
void apply_anchor(const HorizontalAnchor& anchor, MotionFrameBatch& frames, int env);

}  // namespace mpyr::humanoid
