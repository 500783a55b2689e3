// Stage 3b of step(): bias forces C(q, v) v + g(q) by recursive Newton-Euler with zero joint
// acceleration (gravity enters as the acceleration of the world).
#pragma once

#include "engine/block_data.hpp"

namespace mpyr::engine {

// body_force: nbody scratch entries. bias: nv outputs.
template <class L>
void bias_forces(const Model& model, const Kinematics<L>& kin, const Velocities<L>& vel, const L* qvel,
                 Force<L>* body_force, L* bias);

}  // namespace mpyr::engine
