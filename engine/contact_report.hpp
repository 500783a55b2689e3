// Contact forces of the last physics step, read from the contact record a batch state keeps
// between steps (BatchState::contacts: the warm start of the next step):
// which bodies of an env touch, and how hard, for tasks whose rewards and terminations depend on
// contact (a fall is a non-foot body on the ground; a strike is a hand hitting the target).
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "engine/batch_state.hpp"
#include "engine/collision.hpp"

namespace mpyr::engine {

// The bodies (geom_a's, geom_b's) of a contact candidate id; throws std::out_of_range for an id
// that names no pair of the plan.
std::pair<int, int> contact_bodies(const Model& model, const CollisionPlan& plan, int candidate_id);

// out[b * num_envs + e]: the sum of the normal forces (N) on body b of env e over its active
// contacts of the last step; both bodies of a contact get it (body 0, the world, collects the
// ground's). out is resized to nbody * num_envs.
template <class Real>
void body_contact_forces(const Model& model, const CollisionPlan& plan,
                         const BatchState<Real>& state, std::vector<double>& out);

// out[e]: the sum of the normal forces (N) of the contacts between bodies a and b of env e (in
// either order) in the last step; out has num_envs entries.
template <class Real>
void pair_contact_forces(const Model& model, const CollisionPlan& plan,
                         const BatchState<Real>& state, int body_a, int body_b,
                         std::span<double> out);

}  // namespace mpyr::engine
