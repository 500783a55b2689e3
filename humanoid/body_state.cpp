// Conversions per env in double precision: the RL loop calls this once per control step, and
// forward kinematics of 24 bodies is small next to the 4 physics substeps it follows.
#include "humanoid/body_state.hpp"

#include <stdexcept>

#include "engine/block_data.hpp"
#include "engine/kinematics.hpp"
#include "engine/tree_layout.hpp"

namespace mpyr::humanoid {

template <class Real>
void body_state_from_engine(const engine::Model& model, const HingeLayout& layout, const engine::BatchState<Real>& state,
                            MotionFrameBatch& out) {
  const engine::TreeLayout tree = engine::TreeLayout::build(model);  // small next to num_envs FK passes
  engine::Kinematics<double> kin;
  kin.resize(model);
  engine::Velocities<double> vel;
  vel.resize(model);
  std::vector<double> qpos(static_cast<std::size_t>(model.nq)), qvel(static_cast<std::size_t>(model.nv));
  if (out.num_envs != state.num_envs) out.resize(state.num_envs);
  for (int e = 0; e < state.num_envs; ++e) {
    for (int i = 0; i < model.nq; ++i) qpos[static_cast<std::size_t>(i)] = static_cast<double>(state.q(i, e));
    for (int i = 0; i < model.nv; ++i) qvel[static_cast<std::size_t>(i)] = static_cast<double>(state.v(i, e));
    engine::forward_kinematics(model, tree, qpos.data(), kin);
    engine::body_velocities(model, kin, qvel.data(), vel);
    for (int j = 0; j < kSmplJointCount; ++j) {
      const auto b = static_cast<std::size_t>(layout.body[static_cast<std::size_t>(j)]);
      const auto& p = kin.body_pos[b];
      const auto& q = kin.body_quat[b];
      const auto& c = kin.reference_point[b];
      const auto& v = vel.body_velocity[b];
      // Spatial velocity is about the tree's reference point c; the body origin moves with v + w x (p - c).
      const double rx = p.x - c.x, ry = p.y - c.y, rz = p.z - c.z;
      const double lin[3] = {v.linear.x + v.angular.y * rz - v.angular.z * ry, v.linear.y + v.angular.z * rx - v.angular.x * rz,
                             v.linear.z + v.angular.x * ry - v.angular.y * rx};
      const double pos[3] = {p.x, p.y, p.z}, ang[3] = {v.angular.x, v.angular.y, v.angular.z};
      const double rot[4] = {q.w, q.x, q.y, q.z};
      for (int k = 0; k < 3; ++k) {
        out.at(out.body_position, 3 * j + k, e) = pos[k];
        out.at(out.body_linear_velocity, 3 * j + k, e) = lin[k];
        out.at(out.body_angular_velocity, 3 * j + k, e) = ang[k];
      }
      for (int k = 0; k < 4; ++k) out.at(out.body_rotation, 4 * j + k, e) = rot[k];
    }
    for (std::size_t h = 0; h < kHingeCount; ++h) {
      out.at(out.hinge_angle, static_cast<int>(h), e) = qpos[static_cast<std::size_t>(layout.qpos[h])] - model.qpos0[static_cast<std::size_t>(layout.qpos[h])];
      out.at(out.hinge_velocity, static_cast<int>(h), e) = qvel[static_cast<std::size_t>(layout.dof[h])];
    }
  }
}

template <class Real>
void set_reference_state(const engine::Model& model, const HingeLayout& layout, const MotionFrameBatch& reference,
                         std::span<const int> envs, engine::BatchState<Real>& state) {
  if (static_cast<int>(envs.size()) != reference.num_envs)
    throw std::invalid_argument("set_reference_state: " + std::to_string(envs.size()) + " envs for " +
                                std::to_string(reference.num_envs) + " reference entries");
  for (int i = 0; i < reference.num_envs; ++i) {
    const int e = envs[static_cast<std::size_t>(i)];
    const Quat q = quat_normalized({reference.at(reference.body_rotation, 0, i), reference.at(reference.body_rotation, 1, i),
                                    reference.at(reference.body_rotation, 2, i), reference.at(reference.body_rotation, 3, i)});
    for (int k = 0; k < 3; ++k) {
      state.q(layout.root_qpos + k, e) = static_cast<Real>(reference.at(reference.body_position, k, i));
      state.v(layout.root_dof + k, e) = static_cast<Real>(reference.at(reference.body_linear_velocity, k, i));
    }
    for (int k = 0; k < 4; ++k) state.q(layout.root_qpos + 3 + k, e) = static_cast<Real>(q[static_cast<std::size_t>(k)]);
    const Vec3 w_world = {reference.at(reference.body_angular_velocity, 0, i), reference.at(reference.body_angular_velocity, 1, i),
                          reference.at(reference.body_angular_velocity, 2, i)};
    const Vec3 w_body = quat_rotate(quat_conjugate(q), w_world);
    for (int k = 0; k < 3; ++k) state.v(layout.root_dof + 3 + k, e) = static_cast<Real>(w_body[static_cast<std::size_t>(k)]);
    for (std::size_t h = 0; h < kHingeCount; ++h) {
      const double angle = reference.at(reference.hinge_angle, static_cast<int>(h), i);
      state.q(layout.qpos[h], e) = static_cast<Real>(angle + model.qpos0[static_cast<std::size_t>(layout.qpos[h])]);
      state.v(layout.dof[h], e) = static_cast<Real>(reference.at(reference.hinge_velocity, static_cast<int>(h), i));
      // The PD law compares targets with qpos itself, not with the offset from qpos0.
      if (layout.actuator[h] >= 0)
        state.u(layout.actuator[h], e) = static_cast<Real>(angle + model.qpos0[static_cast<std::size_t>(layout.qpos[h])]);
    }
  }
}

template void body_state_from_engine<float>(const engine::Model&, const HingeLayout&, const engine::BatchState<float>&, MotionFrameBatch&);
template void body_state_from_engine<double>(const engine::Model&, const HingeLayout&, const engine::BatchState<double>&, MotionFrameBatch&);
template void set_reference_state<float>(const engine::Model&, const HingeLayout&, const MotionFrameBatch&, std::span<const int>,
                                         engine::BatchState<float>&);
template void set_reference_state<double>(const engine::Model&, const HingeLayout&, const MotionFrameBatch&, std::span<const int>,
                                          engine::BatchState<double>&);

}  // namespace mpyr::humanoid
