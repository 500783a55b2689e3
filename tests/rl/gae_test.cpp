// SMDP GAE against hand-computed sequences (terminations, truncations, mixed durations), and
// against a textbook one-step GAE written here independently when every decision lasts one step.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nn/random.hpp"
#include "rl/gae.hpp"
#include "rl/rollout_storage.hpp"

namespace mpyr::rl {
namespace {

// gamma = 0.5, lambda = 0.5. Decisions (worked by hand in the comments):
//   0: h=2, rewards 1,2   r̄ = 2,   γ̄ = 0.25, V = 1, V(next) = 2
//   1: h=1, reward 4      r̄ = 4,   γ̄ = 0.5,  V = 2, V(next) = 3
//   2: terminated after 2 r̄ = 1.5, γ̄ = 0,    V = 3
//   3: truncated after 2  r̄ = 3,   γ̄ = 0.25, V = 4, V(final obs) = 8
//   4: h=1, reward 1      r̄ = 1,   γ̄ = 0.5,  V = 5, V(o_T) = 2
// δ = (1.5, 3.5, -1.5, 1, -3); A4 = -3; A3 = 1 (cut: next episode); A2 = -1.5;
// A1 = 3.5 + 0.5*0.5*(-1.5) = 3.125; A0 = 1.5 + 0.25*0.5*3.125 = 1.890625.
TEST(SmdpGae, HandComputedMixedDurationsTerminationTruncation) {
  const float reward[5] = {2, 4, 1.5f, 3, 1};
  const float discount[5] = {0.25f, 0.5f, 0, 0.25f, 0.5f};
  const float value[5] = {1, 2, 3, 4, 5};
  const float next_value[5] = {2, 3, 0, 8, 2};
  const uint8_t episode_end[5] = {0, 0, 1, 1, 0};
  float advantage[5], returns[5];
  smdp_gae(5, reward, discount, value, next_value, episode_end, 0.5, advantage, returns);
  const float expected[5] = {1.890625f, 3.125f, -1.5f, 1.0f, -3.0f};
  for (int n = 0; n < 5; ++n) {
    EXPECT_FLOAT_EQ(advantage[n], expected[n]) << n;
    EXPECT_FLOAT_EQ(returns[n], expected[n] + value[n]) << n;
  }
}

// The λ factor is λ·γ̄_n per decision (the paper), not λ^{h_n}·γ̄_n: with a 3-step decision
// followed by one more, A0 = δ0 + γ^3 λ δ1.
TEST(SmdpGae, LambdaIsAppliedOncePerDecision) {
  const double gamma = 0.9, lambda = 0.8;
  const float g3 = static_cast<float>(gamma * gamma * gamma);
  const float reward[2] = {1.0f, 2.0f}, discount[2] = {g3, static_cast<float>(gamma)};
  const float value[2] = {0.5f, 0.25f}, next_value[2] = {0.25f, 1.0f};
  const uint8_t end[2] = {0, 0};
  float advantage[2], returns[2];
  smdp_gae(2, reward, discount, value, next_value, end, lambda, advantage, returns);
  const double d1 = 2.0 + gamma * 1.0 - 0.25;
  const double d0 = 1.0 + g3 * 0.25 - 0.5;
  EXPECT_NEAR(advantage[1], d1, 1e-6);
  EXPECT_NEAR(advantage[0], d0 + g3 * lambda * d1, 1e-6);
}

// Textbook GAE over one env's steps: A_t = sum_k (γλ)^k δ_{t+k}, the sum stopping after a
// terminal step; δ_t = r_t + γ V_{t+1} (1 - done_t) - V_t with V_T the bootstrap value.
std::vector<double> textbook_gae(const std::vector<double>& r, const std::vector<double>& v, double last_value,
                                 const std::vector<int>& done, double gamma, double lambda) {
  const size_t T = r.size();
  std::vector<double> delta(T), advantage(T, 0.0);
  for (size_t t = 0; t < T; ++t) {
    const double next = t + 1 < T ? v[t + 1] : last_value;
    delta[t] = r[t] + gamma * next * (1 - done[t]) - v[t];
  }
  for (size_t t = 0; t < T; ++t) {
    double weight = 1.0;
    for (size_t k = t; k < T; ++k) {
      advantage[t] += weight * delta[k];
      if (done[k]) break;
      weight *= gamma * lambda;
    }
  }
  return advantage;
}

TEST(SmdpGae, OneStepDecisionsThroughStorageEqualTextbookGae) {
  const int envs = 3, horizon = 32;
  const double gamma = 0.99, lambda = 0.95;
  RolloutStorage storage(envs, horizon, 2, 1, gamma);
  nn::Random random(7);
  std::vector<std::vector<double>> r(envs), v(envs);
  std::vector<std::vector<int>> done(envs);
  std::vector<uint8_t> mask(envs, 1);
  std::vector<float> obs(envs * 2, 0.0f), act(envs, 0.0f), lp(envs, 0.0f), values(envs), rewards(envs),
      dummy(envs, 0.0f);
  std::vector<uint8_t> term(envs), trunc(envs, 0);
  storage.begin_rollout();
  for (int t = 0; t < horizon; ++t) {
    for (int e = 0; e < envs; ++e) {
      values[e] = static_cast<float>(random.uniform(-2, 2));
      rewards[e] = static_cast<float>(random.uniform(-1, 1));
      term[e] = random.uniform() < 0.1;
      v[e].push_back(values[e]);
      r[e].push_back(rewards[e]);
      done[e].push_back(term[e]);
    }
    storage.begin_decisions(mask.data(), obs.data(), act.data(), lp.data(), values.data());
    storage.add_step(rewards.data(), term.data(), trunc.data(), dummy.data());
  }
  const std::vector<float> last = {0.3f, -0.7f, 1.1f};
  storage.end_rollout(mask.data(), last.data());
  compute_advantages(storage, lambda);
  int terminations = 0;
  for (int e = 0; e < envs; ++e) {
    ASSERT_EQ(storage.count(e), horizon);
    const auto expected = textbook_gae(r[e], v[e], last[e], done[e], gamma, lambda);
    for (int t = 0; t < horizon; ++t) {
      const size_t s = static_cast<size_t>(storage.slot(e, t));
      EXPECT_NEAR(storage.advantages()[s], expected[t], 1e-5) << e << " " << t;
      EXPECT_NEAR(storage.returns()[s], expected[t] + v[e][t], 1e-5);
      terminations += done[e][t];
    }
  }
  EXPECT_GT(terminations, 3);  // the sequence really exercises episode boundaries
}

// Fixed action repeat H: GAE over every H-th state with accumulated rewards and γ^H discount,
// compared with textbook GAE over the decision chain (rewards pre-summed by hand here).
TEST(SmdpGae, FixedRepeatEqualsGaeOnTheSubsampledChain) {
  const int H = 4, decisions = 6, horizon = H * decisions;
  const double gamma = 0.95, lambda = 0.9;
  RolloutStorage storage(1, horizon, 1, 1, gamma);
  nn::Random random(3);
  std::vector<double> chain_r(decisions, 0.0), chain_v;
  std::vector<int> chain_done(decisions, 0);
  std::vector<float> zero(1, 0.0f);
  std::vector<uint8_t> no(1, 0);
  storage.begin_rollout();
  for (int t = 0; t < horizon; ++t) {
    const std::vector<uint8_t> mask = {static_cast<uint8_t>(t % H == 0)};
    const std::vector<float> value = {static_cast<float>(random.uniform(-1, 1))};
    if (mask[0]) chain_v.push_back(value[0]);
    storage.begin_decisions(mask.data(), zero.data(), zero.data(), zero.data(), value.data());
    const float reward = static_cast<float>(random.uniform(0, 1));
    chain_r[static_cast<size_t>(t / H)] += std::pow(gamma, t % H) * reward;
    storage.add_step(&reward, no.data(), no.data(), zero.data());
  }
  const std::vector<uint8_t> yes = {1};
  const std::vector<float> last = {0.5f};
  storage.end_rollout(yes.data(), last.data());
  compute_advantages(storage, lambda);
  ASSERT_EQ(storage.count(0), decisions);
  const auto expected = textbook_gae(chain_r, chain_v, last[0], chain_done, std::pow(gamma, H), lambda);
  for (int n = 0; n < decisions; ++n) EXPECT_NEAR(storage.advantages()[static_cast<size_t>(n)], expected[n], 1e-5) << n;
}

}  // namespace
}  // namespace mpyr::rl
