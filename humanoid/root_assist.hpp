// A test and visualisation aid: holding the humanoid's root on its reference (position,
// orientation and velocities overwritten each step), so that PD tracking of the hinges can be
// judged without balance. Also sets the PD targets to the reference hinge angles.
#pragma once

#include "engine/batch_state.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

// Env e takes reference entry e: root qpos/qvel from the reference root (angular velocity in the
// Pelvis frame, as MuJoCo's free joint).
template <class Real>
void hold_root_on_reference(const HingeLayout& layout, const MotionFrameBatch& reference, engine::BatchState<Real>& state);

// Env e's PD targets = hinge angles of reference entry e.
template <class Real>
void set_pd_targets_from_reference(const HingeLayout& layout, const MotionFrameBatch& reference,
                                   engine::BatchState<Real>& state);

}  // namespace mpyr::humanoid
