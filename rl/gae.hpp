// SMDP generalized advantage estimation over decision indices (paper appendix, "SMDP Generalized
// Advantage Estimation"): δ_n = r̄_n + γ̄_n V(o_{n+1}) - V(o_n), A_n = δ_n + γ̄_n λ A_{n+1},
// V̂_n = A_n + V(o_n). With every decision one step long it is ordinary GAE.
#pragma once

#include <cstdint>

#include "rl/rollout_storage.hpp"

namespace mpyr::rl {

// One env's sequence of count decisions, in order. The λ-discount between decisions is
// λ·γ̄_n as the paper writes it (not λ^{h_n}·γ̄_n): λ is applied once per decision, so a long
// option is not traced back more weakly than a one-step one. episode_end[n] cuts the recursion
// (A_{n+1} := 0) because decision n+1 belongs to the next episode; on truncation δ_n still
// bootstraps from next_value[n] = V(final observation) with γ̄_n = γ^{m_n}, on termination
// γ̄_n = 0. The last decision of the sequence has no successor in the rollout, so A_{count} = 0
// and δ alone bootstraps from next_value (the rollout-end value). Sums run in double.
void smdp_gae(int count, const float* reward_sum, const float* discount, const float* value,
              const float* next_value, const uint8_t* episode_end, double lambda, float* advantage,
              float* returns);

// Runs smdp_gae over every env's completed decisions of a rollout (after end_rollout).
void compute_advantages(RolloutStorage& storage, double lambda);

}  // namespace mpyr::rl
