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
  // Contact slots per environment: 0 (the default) keeps every active candidate, each lane block
  // growing its slots as its contacts need; N > 0 caps them at N, keeping the deepest and
  // counting the rest in BatchState::contact_overflow (the engine's behaviour before 2026-12-25,
  // kept for comparison).
  int max_contacts = 0;
  int solver_iterations = 16;      // projected Gauss-Seidel sweeps, fixed (lockstep, deterministic)
  bool warm_start = true;          // start each contact from its impulses of the previous step
  // Soft constraints in MuJoCo's parameterisation: reference acceleration -b v - k d r with
  // b = 2 / (d tc), k = 1 / (d^2 tc^2 zeta^2), regulariser R = (1 - d) / d * A_ii.
  double contact_timeconst = 0.02;  // s, >= 2 timesteps
  double contact_dampratio = 1.0;
  double contact_impedance = 0.95;
  double limit_timeconst = 0.02;    // s: joint-limit spring/damper relative to the joint inertia
  // Adaptive substeps: a lane whose fastest rotational dof would turn more than substep_angle
  // (rad) in one step takes that step as `substeps` steps of timestep / substeps instead, the
  // others in its block keep their single step. 0.75 rad is 90 rad/s at 1/120 s; substeps = 1
  // turns them off. Near the hinge triples' singular poses one linearised step is not enough
  // (docs/physics.md, "Flagged lanes").
  int substeps = 8;
  double substep_angle = 0.75;
  // A lane whose state is non-finite or exceeds these speeds is flagged and left frozen. The
  // angular bound is on hinge rates, which near a hinge triple's singular pose reach several
  // hundred rad/s while the bodies move at ordinary speeds (docs/physics.md).
  double max_linear_speed = 50.0;    // m/s
  double max_angular_speed = 1000.0; // rad/s
};

}  // namespace mpyr::engine
