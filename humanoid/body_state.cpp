// Engine state to body frames runs once or twice per control step for every env, so it goes
// through the engine's own kinematics over lane blocks: FloatPack lanes (one env each) for float
// states, as the simulator steps them, one env at a time in double for double states.
#include "humanoid/body_state.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "engine/block_data.hpp"
#include "engine/kinematics.hpp"
#include "engine/lane.hpp"
#include "engine/tree_layout.hpp"

namespace mpyr::humanoid {

namespace {

template <class Real>
using LaneOf = std::conditional_t<std::is_same_v<Real, float>, engine::FloatPack, double>;

// The envs of one lane block: lane l is env env[l], for l < lanes. Without a mask they are
// consecutive, and each coordinate's lanes land side by side in the batch.
struct BlockEnvs {
  const int* env;
  int lanes;
  bool consecutive;
};

// Coordinates [0, count) of a state array as lanes of the block; lanes past the last env repeat
// it, so that they stay finite.
template <class L, class Real>
void load_lanes(const engine::AlignedVector<Real>& field, int count, int stride, const BlockEnvs& envs, std::vector<L>& out) {
  alignas(64) Real values[engine::lane_width<L>];
  out.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const Real* row = field.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(stride);
    for (int l = 0; l < engine::lane_width<L>; ++l) values[l] = row[envs.env[std::min(l, envs.lanes - 1)]];
    out[static_cast<std::size_t>(i)] = engine::load<L>(values);
  }
}

// Lane values of x, less `offset` (in double), into coordinate `coord` of `field` of out.
template <class L>
void store_lanes(const L& x, MotionFrameBatch::Field& field, int coord, const BlockEnvs& envs, MotionFrameBatch& out,
                 double offset = 0.0) {
  alignas(64) engine::RealOf<L> values[engine::lane_width<L>];
  engine::store(x, values);
  if (envs.consecutive) {
    double* row = &out.at(field, coord, envs.env[0]);
    for (int l = 0; l < envs.lanes; ++l) row[l] = static_cast<double>(values[l]) - offset;
  } else {
    for (int l = 0; l < envs.lanes; ++l) out.at(field, coord, envs.env[l]) = static_cast<double>(values[l]) - offset;
  }
}

template <class L>
void store_lanes(const engine::Vec3<L>& v, MotionFrameBatch::Field& field, int body, const BlockEnvs& envs, MotionFrameBatch& out) {
  store_lanes(v.x, field, 3 * body, envs, out);
  store_lanes(v.y, field, 3 * body + 1, envs, out);
  store_lanes(v.z, field, 3 * body + 2, envs, out);
}

// Everything one lane block needs, allocated once per call.
template <class L>
struct BlockKinematics {
  engine::TreeLayout tree;
  engine::Kinematics<L> kin;
  engine::Velocities<L> vel;
  std::vector<L> qpos, qvel;
  explicit BlockKinematics(const engine::Model& model) : tree(engine::TreeLayout::build(model)) {
    kin.resize(model);
    vel.resize(model);
  }
};

// Body frames of the block into out. Spatial velocity is about the tree's reference point c; a
// body origin p moves with v + w x (p - c).
template <class L>
void store_bodies(const HingeLayout& layout, const BlockKinematics<L>& k, const BlockEnvs& envs, MotionFrameBatch& out) {
  for (int j = 0; j < kSmplJointCount; ++j) {
    const auto b = static_cast<std::size_t>(layout.body[static_cast<std::size_t>(j)]);
    const engine::Vec3<L>& p = k.kin.body_pos[b];
    const engine::Quat<L>& q = k.kin.body_quat[b];
    const engine::Motion<L>& v = k.vel.body_velocity[b];
    store_lanes(p, out.body_position, j, envs, out);
    store_lanes(v.linear + engine::cross(v.angular, p - k.kin.reference_point[b]), out.body_linear_velocity, j, envs, out);
    store_lanes(v.angular, out.body_angular_velocity, j, envs, out);
    store_lanes(q.w, out.body_rotation, 4 * j, envs, out);
    store_lanes(q.x, out.body_rotation, 4 * j + 1, envs, out);
    store_lanes(q.y, out.body_rotation, 4 * j + 2, envs, out);
    store_lanes(q.z, out.body_rotation, 4 * j + 3, envs, out);
  }
}

template <class L>
void store_hinges(const engine::Model& model, const HingeLayout& layout, const BlockKinematics<L>& k, const BlockEnvs& envs,
                  MotionFrameBatch& out) {
  for (std::size_t h = 0; h < kHingeCount; ++h) {
    const auto qpos = static_cast<std::size_t>(layout.qpos[h]);
    store_lanes(k.qpos[qpos], out.hinge_angle, static_cast<int>(h), envs, out, model.qpos0[qpos]);
    store_lanes(k.qvel[static_cast<std::size_t>(layout.dof[h])], out.hinge_velocity, static_cast<int>(h), envs, out);
  }
}

}  // namespace

template <class Real>
void body_state_from_engine(const engine::Model& model, const HingeLayout& layout, const engine::BatchState<Real>& state,
                            MotionFrameBatch& out, const std::uint8_t* mask) {
  using L = LaneOf<Real>;
  constexpr int width = engine::lane_width<L>;
  const int n = state.num_envs;
  if (out.num_envs != n) out.resize(n);
  // The wanted envs fill the lanes densely: after restarts only the restarted envs need frames.
  std::vector<int> wanted;
  for (int e = 0; e < n; ++e) {
    if (!mask || mask[e]) wanted.push_back(e);
  }
  BlockKinematics<L> k(model);
  for (std::size_t first = 0; first < wanted.size(); first += width) {
    const int lanes = static_cast<int>(std::min<std::size_t>(width, wanted.size() - first));
    const BlockEnvs envs{&wanted[first], lanes, !mask};
    load_lanes(state.qpos, model.nq, state.stride, envs, k.qpos);
    load_lanes(state.qvel, model.nv, state.stride, envs, k.qvel);
    engine::forward_kinematics(model, k.tree, k.qpos.data(), k.kin);
    engine::body_velocities(model, k.kin, k.qvel.data(), k.vel);
    store_bodies(layout, k, envs, out);
    store_hinges(model, layout, k, envs, out);
  }
}

namespace {

// The root of env e from reference entry i.
template <class Real>
void set_root_state(const HingeLayout& layout, const MotionFrameBatch& reference, int i, int e, engine::BatchState<Real>& state) {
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
}

}  // namespace

template <class Real>
void set_reference_state(const engine::Model& model, const HingeLayout& layout, const MotionFrameBatch& reference,
                         std::span<const int> envs, engine::BatchState<Real>& state) {
  if (static_cast<int>(envs.size()) > reference.num_envs)
    throw std::invalid_argument("set_reference_state: " + std::to_string(envs.size()) + " envs for " +
                                std::to_string(reference.num_envs) + " reference entries");
  const int count = static_cast<int>(envs.size());
  for (int i = 0; i < count; ++i) set_root_state(layout, reference, i, envs[static_cast<std::size_t>(i)], state);
  // Hinge by hinge over the envs: both batches keep a coordinate's envs side by side.
  for (std::size_t h = 0; h < kHingeCount; ++h) {
    const int hinge = static_cast<int>(h);
    const double qpos0 = model.qpos0[static_cast<std::size_t>(layout.qpos[h])];
    for (int i = 0; i < count; ++i) {
      const int e = envs[static_cast<std::size_t>(i)];
      const double angle = reference.at(reference.hinge_angle, hinge, i);
      state.q(layout.qpos[h], e) = static_cast<Real>(angle + qpos0);
      state.v(layout.dof[h], e) = static_cast<Real>(reference.at(reference.hinge_velocity, hinge, i));
      // The PD law compares targets with qpos itself, not with the offset from qpos0.
      if (layout.actuator[h] >= 0) state.u(layout.actuator[h], e) = static_cast<Real>(angle + qpos0);
    }
  }
}

template void body_state_from_engine<float>(const engine::Model&, const HingeLayout&, const engine::BatchState<float>&, MotionFrameBatch&,
                                           const std::uint8_t*);
template void body_state_from_engine<double>(const engine::Model&, const HingeLayout&, const engine::BatchState<double>&,
                                            MotionFrameBatch&, const std::uint8_t*);
template void set_reference_state<float>(const engine::Model&, const HingeLayout&, const MotionFrameBatch&, std::span<const int>,
                                         engine::BatchState<float>&);
template void set_reference_state<double>(const engine::Model&, const HingeLayout&, const MotionFrameBatch&, std::span<const int>,
                                          engine::BatchState<double>&);

}  // namespace mpyr::humanoid
