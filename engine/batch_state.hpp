// BatchState: the persistent state of a batch of environments in struct-of-arrays layout. For each
// quantity and coordinate there is one contiguous array over environments, padded to the SIMD
// width: element (coordinate i, env e) lives at [i * stride + e].
#pragma once

#include <cstdint>
#include <vector>

#include "engine/aligned_vector.hpp"
#include "engine/model.hpp"

namespace mpyr::engine {

// One lane block's contacts of its last step: slot k of lane l has its candidate id (-1: none) at
// id[k * lanes + l] and its solved impulses (normal, tangent, tangent) at impulse[(3 k + r) *
// lanes + l].
template <class Real>
struct ContactRecord {
  int slots = 0;
  AlignedVector<Real> id;       // slots * lanes
  AlignedVector<Real> impulse;  // 3 * slots * lanes
  Real id_at(int slot, int lane, int lanes) const { return id[static_cast<size_t>(slot) * lanes + lane]; }
  Real impulse_at(int slot, int component, int lane, int lanes) const {
    return impulse[static_cast<size_t>(3 * slot + component) * lanes + lane];
  }
  // Resizes to `n` slots; new slots hold no contact.
  void resize(int n, int lanes) {
    slots = n;
    id.resize(static_cast<size_t>(n) * lanes, Real(-1));
    impulse.resize(3 * static_cast<size_t>(n) * lanes, Real(0));
  }
};

template <class Real>
struct BatchState {
  int num_envs = 0;
  int stride = 0;  // num_envs rounded up to the lane width
  int nq = 0, nv = 0, nu = 0;
  AlignedVector<Real> qpos;    // nq * stride
  AlignedVector<Real> qvel;    // nv * stride
  AlignedVector<Real> target;  // nu * stride: PD position targets (rad)
  AlignedVector<Real> applied_force;  // nv * stride: extra generalized forces (N, N m)
  // Contact warm start: the contacts of each lane block's last step, matched by candidate id at
  // its next step. A block's record grows and shrinks with its contacts, so a lane block with many
  // contacts costs no memory in the others. lane_width envs per block.
  int lane_width = 1;
  std::vector<ContactRecord<Real>> contacts;  // one per block
  // Diagnostics written by step(), per environment.
  std::vector<std::uint8_t> flagged;       // 1 once the env turned non-finite or too fast
  std::vector<std::int32_t> contact_count; // active contacts in the last step
  std::vector<std::int32_t> contact_overflow;  // candidates dropped at a fixed cap (StepConfig::max_contacts)
  std::vector<std::int32_t> substepped;    // steps taken as substeps (StepConfig::substeps) since the reset
  std::vector<std::uint64_t> steps;        // physics steps taken since the last reset

  BatchState() = default;
  BatchState(const Model& model, int num_envs, int lane_width);

  // The contact records in a layout that does not depend on the lane width, for checkpoints:
  // slots = the most any block holds, id[k * stride + e] and impulse[(3 k + r) * stride + e],
  // slots a block does not hold written as no contact. Importing gives every block `slots` slots;
  // the extra ones hold no contact and change no result.
  int contact_slots_max() const;
  void export_contacts(std::vector<Real>& id, std::vector<Real>& impulse) const;
  void import_contacts(int slots, const std::vector<Real>& id, const std::vector<Real>& impulse);

  // The contact record of env's block, and env's lane in it.
  const ContactRecord<Real>& contacts_of(int env) const { return contacts[static_cast<size_t>(env / lane_width)]; }
  int lane_of(int env) const { return env % lane_width; }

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
