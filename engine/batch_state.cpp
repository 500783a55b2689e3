// BatchState allocation, per-env reset and state hashing.
#include "engine/batch_state.hpp"

#include <cstring>

namespace mpyr::engine {

template <class Real>
BatchState<Real>::BatchState(const Model& model, int envs, int lane_width, int slots)
    : num_envs(envs), nq(model.nq), nv(model.nv), nu(model.nu()), contact_slots(slots) {
  stride = (envs + lane_width - 1) / lane_width * lane_width;
  qpos.assign(static_cast<size_t>(nq) * stride, Real(0));
  qvel.assign(static_cast<size_t>(nv) * stride, Real(0));
  target.assign(static_cast<size_t>(nu) * stride, Real(0));
  applied_force.assign(static_cast<size_t>(nv) * stride, Real(0));
  contact_id.assign(static_cast<size_t>(contact_slots) * stride, Real(-1));
  contact_impulse.assign(3 * static_cast<size_t>(contact_slots) * stride, Real(0));
  flagged.assign(stride, 0);
  contact_count.assign(stride, 0);
  contact_overflow.assign(stride, 0);
  steps.assign(stride, 0);
  reset_all(model);
}

template <class Real>
void BatchState<Real>::reset_env(const Model& model, int env) {
  for (int i = 0; i < nq; ++i) q(i, env) = static_cast<Real>(model.qpos0[i]);
  for (int i = 0; i < nv; ++i) v(i, env) = Real(0);
  for (int i = 0; i < nv; ++i) applied_force[static_cast<size_t>(i) * stride + env] = Real(0);
  for (int a = 0; a < nu; ++a) {
    const int joint = model.actuator_joint[a];
    u(a, env) = static_cast<Real>(model.qpos0[model.joint_qpos_adr[joint]]);
  }
  for (int k = 0; k < contact_slots; ++k) {
    contact_id[static_cast<size_t>(k) * stride + env] = Real(-1);
    for (int r = 0; r < 3; ++r) contact_impulse[static_cast<size_t>(3 * k + r) * stride + env] = Real(0);
  }
  flagged[env] = 0;
  contact_count[env] = 0;
  contact_overflow[env] = 0;
  steps[env] = 0;
}

template <class Real>
int BatchState<Real>::flagged_count() const {
  int n = 0;
  for (int e = 0; e < num_envs; ++e) n += flagged[e];
  return n;
}

template <class Real>
void BatchState<Real>::reset_all(const Model& model) {
  for (int e = 0; e < stride; ++e) reset_env(model, e);
}

namespace {
constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
inline std::uint64_t fnv_bytes(std::uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= kFnvPrime;
  }
  return h;
}
}  // namespace

template <class Real>
std::uint64_t env_state_hash(const BatchState<Real>& state, int env) {
  std::uint64_t h = kFnvOffset;
  for (int i = 0; i < state.nq; ++i) {
    const Real x = state.q(i, env);
    h = fnv_bytes(h, &x, sizeof(x));
  }
  for (int i = 0; i < state.nv; ++i) {
    const Real x = state.v(i, env);
    h = fnv_bytes(h, &x, sizeof(x));
  }
  return h;
}

template <class Real>
std::uint64_t batch_state_hash(const BatchState<Real>& state) {
  std::uint64_t h = kFnvOffset;
  for (int e = 0; e < state.num_envs; ++e) {
    const std::uint64_t x = env_state_hash(state, e);
    h = fnv_bytes(h, &x, sizeof(x));
  }
  return h;
}

template struct BatchState<float>;
template struct BatchState<double>;
template std::uint64_t env_state_hash<float>(const BatchState<float>&, int);
template std::uint64_t env_state_hash<double>(const BatchState<double>&, int);
template std::uint64_t batch_state_hash<float>(const BatchState<float>&);
template std::uint64_t batch_state_hash<double>(const BatchState<double>&);

}  // namespace mpyr::engine
