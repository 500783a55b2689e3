// Stage 4 of step(): joint-space spring-dampers integrated implicitly — PD actuation (kp, kd,
// torque limit), passive stiffness/damping and soft joint limits. Each adds its force to `force`
// and h*d + h^2*k to the diagonal of the mass matrix, so stiff gains stay stable at large steps.
#pragma once

#include "engine/block_data.hpp"
#include "engine/step_config.hpp"

namespace mpyr::engine {

// qpos, qvel: state; target: nu PD targets; force: nv accumulator; mass_matrix: tree-sparse M,
// whose diagonal receives the implicit terms.
template <class L>
void joint_forces(const Model& model, const TreeLayout& layout, const StepConfig& config, const L* qpos,
                  const L* qvel, const L* target, L* force, L* mass_matrix);

}  // namespace mpyr::engine
