// BatchState allocation, per-env reset and state hashing.
#include "engine/batch_state.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace mpyr::engine {

template <class Real>
BatchState<Real>::BatchState(const Model& model, int envs, int lanes)
    : num_envs(envs), nq(model.nq), nv(model.nv), nu(model.nu()), lane_width(lanes) {
  stride = (envs + lane_width - 1) / lane_width * lane_width;
  qpos.assign(static_cast<size_t>(nq) * stride, Real(0));
  qvel.assign(static_cast<size_t>(nv) * stride, Real(0));
  target.assign(static_cast<size_t>(nu) * stride, Real(0));
  applied_force.assign(static_cast<size_t>(nv) * stride, Real(0));
  contacts.assign(static_cast<size_t>(stride / lane_width), ContactRecord<Real>{});
  flagged.assign(stride, 0);
  contact_count.assign(stride, 0);
  contact_overflow.assign(stride, 0);
  substepped.assign(stride, 0);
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
  ContactRecord<Real>& record = contacts[static_cast<size_t>(env / lane_width)];
  const int lane = env % lane_width;
  for (int k = 0; k < record.slots; ++k) {
    record.id[static_cast<size_t>(k) * lane_width + lane] = Real(-1);
    for (int r = 0; r < 3; ++r) record.impulse[static_cast<size_t>(3 * k + r) * lane_width + lane] = Real(0);
  }
  flagged[env] = 0;
  contact_count[env] = 0;
  contact_overflow[env] = 0;
  substepped[env] = 0;
  steps[env] = 0;
}

template <class Real>
int BatchState<Real>::contact_slots_max() const {
  int slots = 0;
  for (const ContactRecord<Real>& record : contacts) slots = std::max(slots, record.slots);
  return slots;
}

template <class Real>
void BatchState<Real>::export_contacts(std::vector<Real>& id, std::vector<Real>& impulse) const {
  const size_t slots = static_cast<size_t>(contact_slots_max()), n = static_cast<size_t>(stride);
  id.assign(slots * n, Real(-1));
  impulse.assign(3 * slots * n, Real(0));
  for (int e = 0; e < stride; ++e) {
    const ContactRecord<Real>& record = contacts_of(e);
    const int lane = lane_of(e);
    for (int k = 0; k < record.slots; ++k) {
      id[static_cast<size_t>(k) * n + e] = record.id_at(k, lane, lane_width);
      for (int r = 0; r < 3; ++r) impulse[static_cast<size_t>(3 * k + r) * n + e] = record.impulse_at(k, r, lane, lane_width);
    }
  }
}

template <class Real>
void BatchState<Real>::import_contacts(int slots, const std::vector<Real>& id, const std::vector<Real>& impulse) {
  const size_t n = static_cast<size_t>(stride);
  if (slots < 0 || id.size() != static_cast<size_t>(slots) * n || impulse.size() != 3 * static_cast<size_t>(slots) * n)
    throw std::invalid_argument("BatchState::import_contacts: " + std::to_string(id.size()) + " ids and " +
                                std::to_string(impulse.size()) + " impulses for " + std::to_string(slots) +
                                " slots of " + std::to_string(stride) + " envs");
  for (ContactRecord<Real>& record : contacts) record.resize(slots, lane_width);
  for (int e = 0; e < stride; ++e) {
    ContactRecord<Real>& record = contacts[static_cast<size_t>(e / lane_width)];
    const int lane = lane_of(e);
    for (int k = 0; k < slots; ++k) {
      record.id[static_cast<size_t>(k) * lane_width + lane] = id[static_cast<size_t>(k) * n + e];
      for (int r = 0; r < 3; ++r)
        record.impulse[static_cast<size_t>(3 * k + r) * lane_width + lane] = impulse[static_cast<size_t>(3 * k + r) * n + e];
    }
  }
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
