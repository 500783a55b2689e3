// StepConfig: numerical parameters of step() that are not part of the model.
#pragma once

#include "engine/model.hpp"

namespace mpyr::engine {

struct StepConfig {
  double timestep = 1.0 / 120.0;   // s
  double gain_scale = 1.0;         // multiplies every joint's kp and kd (stiffness studies)
  bool joint_limits = true;
  // Treat the velocity dependence of the Coriolis/centrifugal forces implicitly: (M + h dC/dv).
  // Explicit, they make the step unstable once h * |omega| nears 1 (tests/engine: energy test).
  bool implicit_coriolis = true;
  bool contacts = true;
  bool self_collision = true;
  int max_contacts = 16;           // contact slots per environment (contact_slots_for: per scene)
  int solver_iterations = 16;      // projected Gauss-Seidel sweeps, fixed (lockstep, deterministic)
  bool warm_start = true;          // start each contact from its impulses of the previous step
  // Soft constraints in MuJoCo's parameterisation: reference acceleration -b v - k d r with
  // b = 2 / (d tc), k = 1 / (d^2 tc^2 zeta^2), regulariser R = (1 - d) / d * A_ii.
  double contact_timeconst = 0.02;  // s, >= 2 timesteps
  double contact_dampratio = 1.0;
  double contact_impedance = 0.95;
  double limit_timeconst = 0.02;    // s: joint-limit spring/damper relative to the joint inertia
  // A lane whose state is non-finite or exceeds these speeds is flagged and left frozen.
  double max_linear_speed = 50.0;   // m/s
  double max_angular_speed = 300.0; // rad/s
};

// Contact slots for a scene: 16 for each free body (the humanoid; each object composed into the
// scene brings its own ground and humanoid contacts). A standing humanoid's feet alone fill 16
// (4 box corners on each foot and toe), so an object beside it with 16 slots in all lost its
// contacts to the deeper foot corners (the strike target's push on the pelvis went unseen).
inline int contact_slots_for(const Model& model) {
  int free_bodies = 0;
  for (const JointType type : model.joint_type) free_bodies += type == JointType::Free ? 1 : 0;
  return 16 * (free_bodies > 1 ? free_bodies : 1);
}

}  // namespace mpyr::engine
