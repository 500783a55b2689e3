// SMDP GAE: the backward recursion over each env's decisions, and its application to a rollout.
#include "rl/gae.hpp"

namespace mpyr::rl {

void smdp_gae(int count, const float* reward_sum, const float* discount, const float* value,
              const float* next_value, const uint8_t* episode_end, double lambda, float* advantage,
              float* returns) {
  double next_advantage = 0.0;  // A_{n+1}; zero past the last decision
  for (int n = count - 1; n >= 0; --n) {
    if (episode_end[n]) next_advantage = 0.0;
    const double delta = static_cast<double>(reward_sum[n]) +
                         static_cast<double>(discount[n]) * next_value[n] - value[n];
    const double a = delta + static_cast<double>(discount[n]) * lambda * next_advantage;
    advantage[n] = static_cast<float>(a);
    returns[n] = static_cast<float>(a + value[n]);
    next_advantage = a;
  }
}

void compute_advantages(RolloutStorage& storage, double lambda) {
  for (int env = 0; env < storage.num_envs(); ++env) {
    const size_t first = static_cast<size_t>(storage.slot(env, 0));
    smdp_gae(storage.count(env), storage.reward_sums().data() + first, storage.discounts().data() + first,
             storage.values().data() + first, storage.next_values().data() + first,
             storage.episode_ends().data() + first, lambda, storage.advantages().data() + first,
             storage.returns().data() + first);
  }
}

}  // namespace mpyr::rl
