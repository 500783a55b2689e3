// Implicit PD, passive spring-damper and joint limits over the lane type.
//
// For a joint force tau = k (q_ref - q) - d v evaluated at the end of the step with semi-implicit
// Euler (v' = v + h a, q' = q + h v'), tau' = k (q_ref - q - h v) - d v - (h d + h^2 k) a. The
// last term moves to the left-hand side: (M + h d + h^2 k) a = k (q_ref - q - h v) - d v + ...
#include "engine/joint_forces.hpp"

namespace mpyr::engine {

template <class L>
void joint_forces(const Model& model, const TreeLayout& layout, const StepConfig& config, const L* qpos,
                  const L* qvel, const L* target, L* force, L* mass_matrix) {
  const L h = splat<L>(config.timestep);
  const L zero = splat<L>(0.0);

  // PD actuation with torque limit. A clamped torque without its implicit terms makes light links
  // switch bang-bang between the limits and blow up, so the limit is met by scaling the joint's
  // gains instead: with the one-dof estimate of the end-of-step torque,
  // tau' = tau * M_dd / (M_dd + h d + h^2 k), gains are scaled by limit / |tau'| where it exceeds
  // the limit, which keeps the implicit stabilisation at every step.
  for (int a = 0; a < model.nu(); ++a) {
    const int j = model.actuator_joint[a];
    if (model.joint_type[j] != JointType::Hinge) continue;
    const int qa = model.joint_qpos_adr[j], d = model.joint_dof_adr[j];
    const double kp = model.joint_kp[j] * config.gain_scale, kd = model.joint_kd[j] * config.gain_scale;
    if (kp == 0.0 && kd == 0.0) continue;
    const L k = splat<L>(kp), c = splat<L>(kd);
    const L tau = k * (target[a] - qpos[qa] - h * qvel[d]) - c * qvel[d];
    const L implicit = h * c + h * h * k;
    L* diag = mass_matrix + layout.row_start[d];
    L scale = splat<L>(1.0);
    const double limit = model.joint_torque_limit[j];
    if (limit > 0.0) {
      const L predicted = lane_abs(tau) * *diag / (*diag + implicit);
      const L lim = splat<L>(limit);
      scale = select(predicted > lim, lim / predicted, scale);
    }
    force[d] += scale * tau;
    *diag += scale * implicit;
  }

  // Passive stiffness (towards qpos0) and damping.
  for (int j = 0; j < model.njoint(); ++j) {
    if (model.joint_type[j] != JointType::Hinge) continue;
    const int qa = model.joint_qpos_adr[j], d = model.joint_dof_adr[j];
    const double ks = model.joint_stiffness.empty() ? 0.0 : model.joint_stiffness[j];
    const double kd = model.dof_damping[d];
    if (ks == 0.0 && kd == 0.0) continue;
    const L k = splat<L>(ks), c = splat<L>(kd);
    force[d] += k * (splat<L>(model.qpos0[qa]) - qpos[qa] - h * qvel[d]) - c * qvel[d];
    mass_matrix[layout.row_start[d]] += h * c + h * h * k;
  }

  // Joint limits: a one-sided, critically damped spring scaled by the joint's inertia, active only
  // while the joint is outside its range.
  if (!config.joint_limits) return;
  const double tc = config.limit_timeconst;
  for (int j = 0; j < model.njoint(); ++j) {
    if (model.joint_type[j] != JointType::Hinge || !model.joint_limited[j]) continue;
    const int qa = model.joint_qpos_adr[j], d = model.joint_dof_adr[j];
    L* diag = mass_matrix + layout.row_start[d];
    const L inertia = *diag;
    const L k = inertia * splat<L>(1.0 / (tc * tc)), c = inertia * splat<L>(2.0 / tc);
    const L lo = splat<L>(model.joint_range[j][0]), hi = splat<L>(model.joint_range[j][1]);
    const L q = qpos[qa];
    const auto below = q < lo, above = q > hi;
    const L violation = select(below, q - lo, select(above, q - hi, zero));
    const auto active = below || above;
    force[d] += select(active, -k * (violation + h * qvel[d]) - c * qvel[d], zero);
    *diag += select(active, h * c + h * h * k, zero);
  }
}

template void joint_forces<double>(const Model&, const TreeLayout&, const StepConfig&, const double*,
                                   const double*, const double*, double*, double*);
template void joint_forces<FloatPack>(const Model&, const TreeLayout&, const StepConfig&, const FloatPack*,
                                      const FloatPack*, const FloatPack*, FloatPack*, FloatPack*);

}  // namespace mpyr::engine
