// Root assist and PD targets from a reference.
#include "humanoid/root_assist.hpp"

#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

template <class Real>
void hold_root_on_reference(const HingeLayout& layout, const MotionFrameBatch& ref, engine::BatchState<Real>& state) {
  for (int e = 0; e < ref.num_envs && e < state.num_envs; ++e) {
    const Quat q = {ref.at(ref.body_rotation, 0, e), ref.at(ref.body_rotation, 1, e), ref.at(ref.body_rotation, 2, e),
                    ref.at(ref.body_rotation, 3, e)};
    const Vec3 w = quat_rotate(quat_conjugate(q), {ref.at(ref.body_angular_velocity, 0, e),
                                                   ref.at(ref.body_angular_velocity, 1, e),
                                                   ref.at(ref.body_angular_velocity, 2, e)});
    for (int k = 0; k < 3; ++k) {
      state.q(layout.root_qpos + k, e) = static_cast<Real>(ref.at(ref.body_position, k, e));
      state.v(layout.root_dof + k, e) = static_cast<Real>(ref.at(ref.body_linear_velocity, k, e));
      state.v(layout.root_dof + 3 + k, e) = static_cast<Real>(w[static_cast<std::size_t>(k)]);
    }
    for (int k = 0; k < 4; ++k) state.q(layout.root_qpos + 3 + k, e) = static_cast<Real>(q[static_cast<std::size_t>(k)]);
  }
}

template <class Real>
void set_pd_targets_from_reference(const HingeLayout& layout, const MotionFrameBatch& ref,
                                   engine::BatchState<Real>& state) {
  for (int e = 0; e < ref.num_envs && e < state.num_envs; ++e)
    for (std::size_t h = 0; h < kHingeCount; ++h)
      if (layout.actuator[h] >= 0) state.u(layout.actuator[h], e) = static_cast<Real>(ref.at(ref.hinge_angle, static_cast<int>(h), e));
}

template void hold_root_on_reference<float>(const HingeLayout&, const MotionFrameBatch&, engine::BatchState<float>&);
template void hold_root_on_reference<double>(const HingeLayout&, const MotionFrameBatch&, engine::BatchState<double>&);
template void set_pd_targets_from_reference<float>(const HingeLayout&, const MotionFrameBatch&, engine::BatchState<float>&);
template void set_pd_targets_from_reference<double>(const HingeLayout&, const MotionFrameBatch&, engine::BatchState<double>&);

}  // namespace mpyr::humanoid
