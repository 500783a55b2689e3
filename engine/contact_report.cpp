// Contact forces per body and per body pair from a batch state's contact record.
#include "engine/contact_report.hpp"

#include <stdexcept>
#include <string>

namespace mpyr::engine {
namespace {

// Calls visit(env, body_a, body_b, normal_force) for every active contact slot of every env. The
// record holds the contact solver's lambda per slot, whose first component is the normal force.
template <class Real, class Visit>
void for_each_contact(const Model& model, const CollisionPlan& plan, const BatchState<Real>& state,
                      Visit visit) {
  for (int e = 0; e < state.num_envs; ++e) {
    const ContactRecord<Real>& record = state.contacts_of(e);
    const int lane = state.lane_of(e);
    for (int k = 0; k < record.slots; ++k) {
      const Real id = record.id_at(k, lane, state.lane_width);
      if (id < Real(0)) continue;
      const double force = static_cast<double>(record.impulse_at(k, 0, lane, state.lane_width));
      const auto [a, b] = contact_bodies(model, plan, static_cast<int>(id));
      visit(e, a, b, force);
    }
  }
}

}  // namespace

std::pair<int, int> contact_bodies(const Model& model, const CollisionPlan& plan,
                                   int candidate_id) {
  const int pair = candidate_id / kCandidatesPerPair;
  if (candidate_id < 0 || pair >= static_cast<int>(plan.pairs.size()))
    throw std::out_of_range("contact_bodies: candidate id " + std::to_string(candidate_id) +
                            " names no pair of the " + std::to_string(plan.pairs.size()) +
                            "-pair collision plan");
  const CollisionPair& p = plan.pairs[static_cast<size_t>(pair)];
  return {model.geom_body[static_cast<size_t>(p.geom_a)],
          model.geom_body[static_cast<size_t>(p.geom_b)]};
}

template <class Real>
void body_contact_forces(const Model& model, const CollisionPlan& plan,
                         const BatchState<Real>& state, std::vector<double>& out) {
  const size_t n = static_cast<size_t>(state.num_envs);
  out.assign(static_cast<size_t>(model.nbody()) * n, 0.0);
  for_each_contact(model, plan, state, [&](int e, int a, int b, double force) {
    out[static_cast<size_t>(a) * n + static_cast<size_t>(e)] += force;
    out[static_cast<size_t>(b) * n + static_cast<size_t>(e)] += force;
  });
}

template <class Real>
void pair_contact_forces(const Model& model, const CollisionPlan& plan,
                         const BatchState<Real>& state, int body_a, int body_b,
                         std::span<double> out) {
  if (out.size() != static_cast<size_t>(state.num_envs))
    throw std::invalid_argument("pair_contact_forces: out has " + std::to_string(out.size()) +
                                " entries for " + std::to_string(state.num_envs) + " envs");
  for (double& f : out) f = 0.0;
  for_each_contact(model, plan, state, [&](int e, int a, int b, double force) {
    if ((a == body_a && b == body_b) || (a == body_b && b == body_a))
      out[static_cast<size_t>(e)] += force;
  });
}

template void body_contact_forces<float>(const Model&, const CollisionPlan&,
                                         const BatchState<float>&, std::vector<double>&);
template void body_contact_forces<double>(const Model&, const CollisionPlan&,
                                          const BatchState<double>&, std::vector<double>&);
template void pair_contact_forces<float>(const Model&, const CollisionPlan&,
                                         const BatchState<float>&, int, int, std::span<double>);
template void pair_contact_forces<double>(const Model&, const CollisionPlan&,
                                          const BatchState<double>&, int, int, std::span<double>);

}  // namespace mpyr::engine
