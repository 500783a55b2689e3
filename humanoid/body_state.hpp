// Between the engine's batch state and the humanoid's body-frame batches (MotionFrameBatch layout):
// world body frames and velocities of simulated envs, and writing a reference state (root pose,
// hinge angles, velocities, PD targets) into envs for reference-state initialisation.
#pragma once

#include <cstdint>
#include <span>

#include "engine/batch_state.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

// Body frames of the envs of `state` with mask[e] != 0 (every env when mask is null) through the
// engine's forward kinematics and body velocities, in the state's precision (float SIMD lanes for
// float states), plus their hinge angles and velocities. out is resized to state.num_envs
// (zeroing it) when it has another size; the other envs of out keep their values.
template <class Real>
void body_state_from_engine(const engine::Model& model, const HingeLayout& layout, const engine::BatchState<Real>& state,
                            MotionFrameBatch& out, const std::uint8_t* mask = nullptr);

// Env envs[i] takes reference entry i (the reference may hold more entries than there are envs;
// those are not read): root qpos from body 0, hinge qpos and PD targets from the
// hinge angles, root qvel (linear world, angular in the Pelvis frame as MuJoCo's free joint) and
// hinge qvel from the reference velocities.
template <class Real>
void set_reference_state(const engine::Model& model, const HingeLayout& layout, const MotionFrameBatch& reference,
                         std::span<const int> envs, engine::BatchState<Real>& state);

}  // namespace mpyr::humanoid
