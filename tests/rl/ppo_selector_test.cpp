// PPO with an interface selector (Mixture of Interfaces, rl/option_likelihood.hpp, rl/ppo.hpp):
// the joint log-probability log p(g) + log N(block g) and its gradient against finite differences;
// the rollout stores exactly that likelihood (networks run by hand); decisions last the chosen
// option's duration and their SMDP reward sums, discounts and durations match hand-computed
// sequences; a rewarded choice gets more probable; the budget cost lowers only the stored reward
// sums, once the ramp has opened.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include "../nn/gradcheck.hpp"
#include "nn/categorical.hpp"
#include "nn/gaussian.hpp"
#include "rl/option_likelihood.hpp"
#include "rl/ppo.hpp"

namespace mpyr::rl {
namespace {

constexpr int kChoices = 3, kBlock = 2, kGaussian = kChoices * kBlock;
constexpr int kDuration[kChoices] = {1, 3, 5};

TEST(OptionLikelihood, JointLogProbAndGradientMatchFiniteDifferences) {
  constexpr int kBatch = 4;
  std::vector<double> mean(kBatch * kGaussian), actions(kBatch * kGaussian),
      logits(kBatch * kChoices);
  const std::vector<double> log_std = {-0.3, 0.2, -1.0, 0.1, -0.5, 0.4};
  const int chosen[kBatch] = {0, 2, 1, 2};
  for (int i = 0; i < kBatch * kGaussian; ++i) {
    mean[i] = 0.3 * std::sin(1.7 * i);
    actions[i] = mean[i] + 0.5 * std::cos(0.9 * i);
  }
  for (int i = 0; i < kBatch * kChoices; ++i) logits[i] = 0.8 * std::sin(2.3 * i + 1.0);
  for (int b = 0; b < kBatch; ++b)  // the blocks not chosen are held at the mean, as PPO does
    for (int j = 0; j < kGaussian; ++j)
      if (j / kBlock != chosen[b]) actions[b * kGaussian + j] = mean[b * kGaussian + j];
  // loss = sum_b w_b log pi_b + sum_b u_b H_b, so both backward inputs are exercised
  const double w[kBatch] = {0.7, -1.3, 0.4, 2.0}, u[kBatch] = {0.5, 0.25, -0.75, 1.5};
  const auto loss = [&] {
    const nn::DiagGaussian<double> g{mean.data(), log_std.data(), true, kBatch, kGaussian};
    double lp[kBatch], h[kBatch], total = 0.0;
    option_log_prob(g, actions.data(), logits.data(), kChoices, chosen, lp, h);
    for (int b = 0; b < kBatch; ++b) total += w[b] * lp[b] + u[b] * h[b];
    return total;
  };
  // against the closed form: log softmax + the chosen block's Gaussian log-density
  {
    const nn::DiagGaussian<double> g{mean.data(), log_std.data(), true, kBatch, kGaussian};
    double lp[kBatch];
    option_log_prob<double>(g, actions.data(), logits.data(), kChoices, chosen, lp, nullptr);
    for (int b = 0; b < kBatch; ++b) {
      double normaliser = 0.0;
      for (int k = 0; k < kChoices; ++k) normaliser += std::exp(logits[b * kChoices + k]);
      double expected = logits[b * kChoices + chosen[b]] - std::log(normaliser);
      for (int j = 0; j < kGaussian; ++j) {
        const double sigma = std::exp(log_std[j]),
                     x = actions[b * kGaussian + j] - mean[b * kGaussian + j];
        expected += -0.5 * x * x / (sigma * sigma) - log_std[j] - 0.5 * std::log(2.0 * M_PI);
      }
      EXPECT_NEAR(lp[b], expected, 1e-12) << "row " << b;
    }
  }
  std::vector<double> d_mean(mean.size(), 0.0), d_logits(logits.size(), 0.0);
  const nn::DiagGaussian<double> g{mean.data(), log_std.data(), true, kBatch, kGaussian};
  option_log_prob_backward(g, actions.data(), logits.data(), kChoices, chosen, w, u, d_mean.data(),
                           d_logits.data());
  nn::test::expect_gradient(logits.data(), d_logits.data(), static_cast<int>(logits.size()), loss,
                            "d_logits");
  // the means of the chosen blocks move the likelihood; the actions are the fixed samples
  for (int b = 0; b < kBatch; ++b)
    for (int j = 0; j < kGaussian; ++j) {
      const int i = b * kGaussian + j;
      if (j / kBlock != chosen[b]) {
        EXPECT_EQ(d_mean[i], 0.0) << "a held column has a gradient (row " << b << ", column " << j
                                  << ")";
        continue;
      }
      const double numeric = nn::test::numeric_derivative(mean[i], loss);
      EXPECT_LT(nn::test::relative_error(d_mean[i], numeric), 1e-6)
          << "d_mean row " << b << " column " << j;
    }
}

// Options of duration 1, 3 or 5 by the choice in the last column; reward of env e at its step t
// (counted from the start) = reward_of(e, t, choice of the running option). Logs every decision.
class OptionEnv final : public VecEnv {
 public:
  struct Decision {
    int env, step, choice;
  };
  OptionEnv(int envs, std::function<float(int, int, int)> reward_of)
      : envs_(envs),
        reward_of_(std::move(reward_of)),
        obs_(envs * 2),
        rewards_(envs),
        flags_(envs, 0),
        decide_(envs, 1),
        remaining_(envs, 0),
        choice_(envs, 0),
        steps_(envs, 0) {}
  int num_envs() const override { return envs_; }
  int obs_dim() const override { return 2; }
  int action_dim() const override { return kGaussian + 1; }
  VecEnvStep reset(uint64_t) override {
    for (int e = 0; e < envs_; ++e) {
      obs_[2 * e] = 0.1f * static_cast<float>(e % 5);
      obs_[2 * e + 1] = 1.0f;
    }
    return view();
  }
  VecEnvStep step(const float* actions) override {
    for (int e = 0; e < envs_; ++e) {
      if (decide_[e]) {
        choice_[e] = static_cast<int>(actions[e * action_dim() + kGaussian]);
        remaining_[e] = kDuration[choice_[e]];
        log.push_back({e, steps_[e], choice_[e]});
      }
      rewards_[e] = reward_of_(e, steps_[e], choice_[e]);
      steps_[e] += 1;
      remaining_[e] -= 1;
      decide_[e] = remaining_[e] == 0;
    }
    return view();
  }
  std::vector<Decision> log;

 private:
  VecEnvStep view() const { return VecEnvStep{obs_, rewards_, flags_, flags_, obs_, decide_}; }
  int envs_;
  std::function<float(int, int, int)> reward_of_;
  std::vector<float> obs_, rewards_;
  std::vector<uint8_t> flags_, decide_;
  std::vector<int> remaining_, choice_, steps_;
};

PpoConfig selector_config() {
  PpoConfig config;
  config.horizon = 16;
  config.epochs = 2;
  config.minibatch_size = 64;
  config.actor_hidden = {16};
  config.critic_hidden = {16};
  config.selector_choices = kChoices;
  config.selector_hidden = {16};
  config.log_std = -1.0;
  config.actor_lr = nn::Schedule::constant(1e-2);
  config.critic_lr = nn::Schedule::constant(1e-2);
  config.seed = 5;
  return config;
}

TEST(PpoSelector, TheRolloutStoresTheJointLikelihoodOfTheChoiceAndItsBlock) {
  OptionEnv env(8, [](int, int, int) { return 0.0f; });
  Ppo ppo(2, kGaussian + 1, 8, selector_config());
  ppo.collect_rollout(env);
  const RolloutStorage& storage = ppo.storage();
  std::vector<int> seen(kChoices, 0);
  for (const int32_t slot : storage.completed()) {
    const float* obs = storage.observation(slot);  // normalised, as the networks saw it
    const float* action = storage.action(slot);
    const int g = static_cast<int>(action[kGaussian]);
    ASSERT_TRUE(g >= 0 && g < kChoices) << "slot " << slot;
    seen[static_cast<size_t>(g)] += 1;
    const float* mean = ppo.policy().actor().forward(obs, 1);
    double expected = 0.0;
    for (int j = g * kBlock; j < (g + 1) * kBlock; ++j) {
      const double x = action[j] - mean[j];
      expected += -0.5 * x * x / std::exp(-2.0) + 1.0 - 0.5 * std::log(2.0 * M_PI);
    }
    const float* logits = ppo.policy().selector().forward(obs, 1);
    float log_p[kChoices];
    nn::categorical_log_softmax(logits, 1, kChoices, log_p);
    expected += log_p[g];
    // the held blocks add their density at the mean, a constant (no effect on ratios or gradients)
    expected += (kGaussian - kBlock) * (1.0 - 0.5 * std::log(2.0 * M_PI));
    EXPECT_NEAR(storage.log_probs()[static_cast<size_t>(slot)], expected, 1e-4) << "slot " << slot;
    const uint8_t* columns = storage.columns(slot);
    ASSERT_NE(columns, nullptr);
    for (int j = 0; j < kGaussian; ++j)
      EXPECT_EQ(columns[j], j / kBlock == g) << "slot " << slot << " column " << j;
  }
  for (int k = 0; k < kChoices; ++k)
    EXPECT_GT(seen[static_cast<size_t>(k)], 0) << "choice " << k << " never drawn";
}

TEST(PpoSelector, DecisionsLastTheChosenDurationWithHandComputedSmdpSums) {
  const auto reward = [](int e, int t, int g) {
    return 0.1f * static_cast<float>(t + 1) + 0.01f * e + 0.001f * g;
  };
  OptionEnv env(6, reward);
  PpoConfig config = selector_config();
  Ppo ppo(2, kGaussian + 1, 6, config);
  ppo.collect_rollout(env);
  const RolloutStorage& storage = ppo.storage();
  // the decisions of each env in order, as the env saw them, closed by the rollout's end
  int checked = 0;
  for (int e = 0; e < 6; ++e) {
    std::vector<OptionEnv::Decision> mine;
    for (const auto& d : env.log)
      if (d.env == e) mine.push_back(d);
    ASSERT_EQ(storage.count(e),
              static_cast<int>(mine.size()) -
                  (mine.back().step + kDuration[mine.back().choice] > config.horizon ? 1 : 0))
        << "env " << e;
    for (int n = 0; n < storage.count(e); ++n) {
      const int slot = storage.slot(e, n);
      const auto& d = mine[static_cast<size_t>(n)];
      const int m = kDuration[d.choice];
      double sum = 0.0;
      for (int k = 0; k < m; ++k)
        sum += std::pow(config.gamma, k) * reward(e, d.step + k, d.choice);
      EXPECT_EQ(static_cast<int>(storage.action(slot)[kGaussian]), d.choice);
      EXPECT_EQ(storage.durations()[static_cast<size_t>(slot)], m)
          << "env " << e << " decision " << n;
      EXPECT_NEAR(storage.reward_sums()[static_cast<size_t>(slot)], sum, 1e-5)
          << "env " << e << " decision " << n;
      EXPECT_NEAR(storage.discounts()[static_cast<size_t>(slot)], std::pow(config.gamma, m), 1e-6);
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

double probability_of(Ppo& ppo, int choice) {
  const float obs[2] = {0.2f, 1.0f};
  std::vector<float> normalised(2);
  ppo.normalizer().normalize(obs, normalised.data(), 1);
  const float* logits = ppo.policy().selector().forward(normalised.data(), 1);
  float log_p[kChoices];
  nn::categorical_log_softmax(logits, 1, kChoices, log_p);
  return std::exp(log_p[choice]);
}

TEST(PpoSelector, ARewardedChoiceGetsMoreProbable) {
  // reward 1 per step while option 1 (duration 3) runs, 0 otherwise
  OptionEnv env(32, [](int, int, int g) { return g == 1 ? 1.0f : 0.0f; });
  Ppo ppo(2, kGaussian + 1, 32, selector_config());
  ppo.collect_rollout(env);
  const double before = probability_of(ppo, 1);
  ppo.update();
  for (int i = 0; i < 30; ++i) ppo.iterate(env);
  const double after = probability_of(ppo, 1);
  EXPECT_GT(after, 0.8) << "p(choice 1) went from " << before << " to " << after;
}

TEST(PpoSelector, TheBudgetCostLowersTheStoredRewardSumsOnceTheRampOpens) {
  const auto reward = [](int, int, int) { return 1.0f; };  // above the 0.85 gate
  PpoConfig config = selector_config();
  config.option_cost = 0.02;
  OptionEnv plain_env(6, reward), costed_env(6, reward);
  Ppo plain(2, kGaussian + 1, 6, selector_config()), costed(2, kGaussian + 1, 6, config);
  for (int i = 0; i < 3; ++i) {
    plain.collect_rollout(plain_env);
    costed.collect_rollout(costed_env);
    // a decision taken in rollout i pays 0.02 * 0.1 * i: the ramp opens after the first rollout;
    // one carried over from rollout i - 1 (its env did not decide at step 0) paid that rollout's
    const double cost = 0.02 * 0.1 * i;
    const RolloutStorage& storage = costed.storage();
    for (int e = 0; e < 6; ++e)
      for (int n = 0; n < storage.count(e); ++n) {
        const int slot = storage.slot(e, n);
        const bool carried = n == 0 && !storage.decision_mask(0)[static_cast<size_t>(e)];
        const double paid = carried ? 0.02 * 0.1 * std::max(i - 1, 0) : cost;
        EXPECT_NEAR(storage.reward_sums()[static_cast<size_t>(slot)],
                    plain.storage().reward_sums()[static_cast<size_t>(slot)] - paid, 1e-6)
            << "rollout " << i << " env " << e << " decision " << n
            << (carried ? " (carried)" : "");
      }
    const PpoUpdateStats a = plain.update(), b = costed.update();
    EXPECT_EQ(a.mean_reward, b.mean_reward) << "the logged reward is the unpenalised one";
    EXPECT_NEAR(b.option_cost, cost, 1e-12);
  }
  EXPECT_NEAR(costed.option_cost_ramp(), 0.3, 1e-12);
}

}  // namespace
}  // namespace mpyr::rl
