// BatchState: the persistent state of a batch of environments in struct-of-arrays layout. For each
// quantity and coordinate there is one contiguous array over environments, padded to the SIMD
// width: element (coordinate i, env e) lives at [i * stride + e].
#pragma once

#include <cstdint>
#include <vector>

#include "engine/aligned_vector.hpp"
#include "engine/model.hpp"

namespace mpyr::engine {

template <class Real>
struct BatchState {
  int num_envs = 0;
  int stride = 0;  // num_envs rounded up to the lane width
  int nq = 0, nv = 0, nu = 0;
  AlignedVector<Real> qpos;    // nq * stride
  AlignedVector<Real> qvel;    // nv * stride
  AlignedVector<Real> target;  // nu * stride: PD position targets (rad)
  AlignedVector<Real> applied_force;  // nv * stride: extra generalized forces (N, N m)
  // Contact warm start: each slot's candidate id (-1: none) and its solved impulses (normal,
  // tangent, tangent) from the previous step, matched by id at the next step.
  int contact_slots = 0;
  AlignedVector<Real> contact_id;       // contact_slots * stride
  AlignedVector<Real> contact_impulse;  // 3 * contact_slots * stride
  // Diagnostics written by step(), per environment.
  std::vector<std::uint8_t> flagged;       // 1 once the env turned non-finite or too fast
  std::vector<std::int32_t> contact_count; // active contacts in the last step
  std::vector<std::int32_t> contact_overflow;  // candidates dropped because all slots were used
  std::vector<std::uint64_t> steps;        // physics steps taken since the last reset

  BatchState() = default;
  BatchState(const Model& model, int num_envs, int lane_width, int contact_slots = 16);

  Real& q(int coord, int env) { return qpos[static_cast<size_t>(coord) * stride + env]; }
  Real& v(int coord, int env) { return qvel[static_cast<size_t>(coord) * stride + env]; }
  Real& u(int coord, int env) { return target[static_cast<size_t>(coord) * stride + env]; }
  Real q(int coord, int env) const { return qpos[static_cast<size_t>(coord) * stride + env]; }
  Real v(int coord, int env) const { return qvel[static_cast<size_t>(coord) * stride + env]; }

  // Puts env back to the model's reference configuration at rest, PD targets at the rest pose,
  // and clears its diagnostics. Padding lanes hold copies of the reference state.
  void reset_env(const Model& model, int env);
  void reset_all(const Model& model);

  // Environments currently flagged (frozen after turning non-finite or too fast).
  int flagged_count() const;
};

// Order-sensitive 64-bit hash of one environment's positions and velocities (bit patterns).
template <class Real>
std::uint64_t env_state_hash(const BatchState<Real>& state, int env);
// Hash over all environments, combining env_state_hash in env order.
template <class Real>
std::uint64_t batch_state_hash(const BatchState<Real>& state);

}  // namespace mpyr::engine
