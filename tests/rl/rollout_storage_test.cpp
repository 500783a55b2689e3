// Rollout storage: r̄_n, γ̄_n, durations, bootstrap values and compact per-env layout for mixed
// decision lengths, terminations, truncations, and a decision carried across two rollouts.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "rl/rollout_storage.hpp"

namespace mpyr::rl {
namespace {

// Drives a storage with one scalar observation/action per env; the observation of a decision
// is set to a recognisable value so tests can tell slots apart.
struct Driver {
  RolloutStorage& storage;
  int envs;
  void decide(const std::vector<uint8_t>& mask, const std::vector<float>& values, float obs_tag) {
    std::vector<float> obs(static_cast<size_t>(envs)), act(static_cast<size_t>(envs)), lp(static_cast<size_t>(envs));
    for (int e = 0; e < envs; ++e) obs[static_cast<size_t>(e)] = obs_tag + static_cast<float>(e);
    for (int e = 0; e < envs; ++e) act[static_cast<size_t>(e)] = -obs[static_cast<size_t>(e)];
    for (int e = 0; e < envs; ++e) lp[static_cast<size_t>(e)] = 0.5f * obs[static_cast<size_t>(e)];
    storage.begin_decisions(mask.data(), obs.data(), act.data(), lp.data(), values.data());
  }
  void step(const std::vector<float>& rewards, const std::vector<uint8_t>& term,
            const std::vector<uint8_t>& trunc, const std::vector<float>& trunc_values) {
    storage.add_step(rewards.data(), term.data(), trunc.data(), trunc_values.data());
  }
};

TEST(RolloutStorage, MixedDurationsTerminationTruncationAndCarryOver) {
  const double gamma = 0.5;
  RolloutStorage storage(2, 8, 1, 1, gamma);
  Driver d{storage, 2};
  storage.begin_rollout();
  // Env 0: decisions at steps 0 (2 steps), 2 (1), 3 (terminated after 2), 5 (truncated after 2), 7.
  // Env 1: action repeat 3: decisions at steps 0, 3, 6; the last is still running at the end.
  const std::vector<std::vector<uint8_t>> mask = {{1, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 0},
                                                  {1, 0}, {0, 1}, {1, 0}};
  const std::vector<float> r0 = {1, 2, 4, 1, 1, 2, 2, 1};
  const std::vector<float> r1 = {1, 1, 1, 2, 2, 2, 3, 3};
  for (int t = 0; t < 8; ++t) {
    const std::vector<float> values = {static_cast<float>(t + 1), static_cast<float>(10 + t)};
    d.decide(mask[static_cast<size_t>(t)], values, static_cast<float>(100 * t));
    const uint8_t term0 = t == 4, trunc0 = t == 6;
    d.step({r0[static_cast<size_t>(t)], r1[static_cast<size_t>(t)]}, {term0, 0}, {trunc0, 0}, {8.0f, -99.0f});
  }
  const std::vector<uint8_t> next_mask = {1, 0};
  const std::vector<float> next_values = {2.0f, 77.0f};
  storage.end_rollout(next_mask.data(), next_values.data());

  ASSERT_EQ(storage.count(0), 5);
  ASSERT_EQ(storage.count(1), 2);
  ASSERT_EQ(storage.completed().size(), 7u);
  const int s0 = storage.slot(0, 0);
  const float expected_r[5] = {1 + 0.5f * 2, 4, 1 + 0.5f * 1, 2 + 0.5f * 2, 1};
  const float expected_g[5] = {0.25f, 0.5f, 0.0f, 0.25f, 0.5f};
  const int expected_m[5] = {2, 1, 2, 2, 1};
  // Successor's value, V(final obs) on truncation, 0 on termination, V(o_T) at the end.
  const float expected_next[5] = {3, 4, 0, 8, 2};
  const uint8_t expected_end[5] = {0, 0, 1, 1, 0};
  const float expected_obs[5] = {0, 200, 300, 500, 700};
  for (int n = 0; n < 5; ++n) {
    const size_t s = static_cast<size_t>(s0 + n);
    EXPECT_FLOAT_EQ(storage.reward_sums()[s], expected_r[n]) << n;
    EXPECT_FLOAT_EQ(storage.discounts()[s], expected_g[n]) << n;
    EXPECT_EQ(storage.durations()[s], expected_m[n]) << n;
    EXPECT_FLOAT_EQ(storage.next_values()[s], expected_next[n]) << n;
    EXPECT_EQ(storage.episode_ends()[s], expected_end[n]) << n;
    EXPECT_FLOAT_EQ(storage.observation(s0 + n)[0], expected_obs[n]) << n;
    EXPECT_FLOAT_EQ(storage.action(s0 + n)[0], -expected_obs[n]) << n;
    EXPECT_FLOAT_EQ(storage.log_probs()[s], 0.5f * expected_obs[n]) << n;
  }
  const size_t s1 = static_cast<size_t>(storage.slot(1, 0));
  EXPECT_FLOAT_EQ(storage.reward_sums()[s1], 1 + 0.5f + 0.25f);
  EXPECT_FLOAT_EQ(storage.reward_sums()[s1 + 1], 2 + 1 + 0.5f);
  EXPECT_FLOAT_EQ(storage.discounts()[s1 + 1], 0.125f);
  EXPECT_FLOAT_EQ(storage.next_values()[s1], 13.0f);     // value given at step 3
  EXPECT_FLOAT_EQ(storage.next_values()[s1 + 1], 16.0f);  // value of the running decision
  EXPECT_EQ(storage.decision_mask(6)[1], 1);
  EXPECT_EQ(storage.decision_mask(6)[0], 0);

  // Next rollout: env 1's decision from step 6 continues in slot 0 for one more step.
  storage.begin_rollout();
  d.decide({1, 0}, {5.0f, -1.0f}, 1000.0f);
  d.step({0.0f, 4.0f}, {0, 0}, {0, 0}, {0, 0});
  const std::vector<uint8_t> all = {1, 1};
  const std::vector<float> last = {6.0f, 9.0f};
  storage.end_rollout(all.data(), last.data());
  ASSERT_EQ(storage.count(1), 1);
  EXPECT_FLOAT_EQ(storage.reward_sums()[s1], 3 + 0.5f * 3 + 0.25f * 4);
  EXPECT_FLOAT_EQ(storage.discounts()[s1], 0.125f);
  EXPECT_EQ(storage.durations()[s1], 3);
  EXPECT_FLOAT_EQ(storage.observation(static_cast<int>(s1))[0], 601.0f);
  EXPECT_FLOAT_EQ(storage.values()[s1], 16.0f);
  EXPECT_FLOAT_EQ(storage.next_values()[s1], 9.0f);
}

TEST(RolloutStorage, SteppingWithoutADecisionIsAnError) {
  RolloutStorage storage(1, 4, 1, 1, 0.9);
  storage.begin_rollout();
  const std::vector<float> r = {1}, v = {0};
  const std::vector<uint8_t> no = {0};
  EXPECT_THROW(storage.add_step(r.data(), no.data(), no.data(), v.data()), std::logic_error);
}

}  // namespace
}  // namespace mpyr::rl

namespace mpyr::rl {
namespace {

// A decision running across the rollout boundary survives save_carried / load_carried into a
// fresh storage: the next rollout closes it with the same reward sum, discount and duration as
// the storage that never stopped (what a resumed SMDP run needs).
TEST(RolloutStorage, CarriedDecisionsSurviveACheckpoint) {
  const double gamma = 0.9;
  RolloutStorage a(2, 4, 1, 1, gamma), b(2, 4, 1, 1, gamma);
  Driver da{a, 2};
  const std::vector<uint8_t> none(2, 0);
  const std::vector<float> zero(2, 0.0f);
  // env 0 decides every 3 steps (0, 3, 6), env 1 every 5 (0, 5): both run across step 4
  const auto mask_at = [](int t) { return std::vector<uint8_t>{t % 3 == 0, t % 5 == 0}; };
  const auto rewards_at = [](int t) { return std::vector<float>{0.1f * (t + 1), -0.2f * (t + 1)}; };
  a.begin_rollout();
  for (int t = 0; t < 4; ++t) {
    da.decide(mask_at(t), {1.0f + t, 2.0f + t}, 10.0f * t);
    da.step(rewards_at(t), none, none, zero);
  }
  a.end_rollout(mask_at(4).data(), std::vector<float>{7.0f, 8.0f}.data());
  nn::Checkpoint checkpoint;
  a.save_carried(checkpoint, "carried");
  b.load_carried(checkpoint, "carried");
  for (RolloutStorage* s : {&a, &b}) {
    Driver d{*s, 2};
    s->begin_rollout();
    for (int t = 4; t < 8; ++t) {
      d.decide(mask_at(t), {1.0f + t, 2.0f + t}, 10.0f * t);
      d.step(rewards_at(t), none, none, zero);
    }
    s->end_rollout(std::vector<uint8_t>{1, 1}.data(), std::vector<float>{7.0f, 8.0f}.data());
  }
  ASSERT_EQ(a.completed().size(), b.completed().size());
  ASSERT_GE(a.completed().size(), 3u);
  for (size_t i = 0; i < a.completed().size(); ++i) {
    const int sa = a.completed()[i], sb = b.completed()[i];
    EXPECT_EQ(sa, sb);
    EXPECT_EQ(a.observation(sa)[0], b.observation(sb)[0]) << "decision " << i;
    EXPECT_EQ(a.action(sa)[0], b.action(sb)[0]);
    EXPECT_EQ(a.log_probs()[sa], b.log_probs()[sb]);
    EXPECT_EQ(a.values()[sa], b.values()[sb]);
    EXPECT_EQ(a.reward_sums()[sa], b.reward_sums()[sb]) << "decision " << i;
    EXPECT_EQ(a.discounts()[sa], b.discounts()[sb]);
    EXPECT_EQ(a.durations()[sa], b.durations()[sb]);
    EXPECT_EQ(a.next_values()[sa], b.next_values()[sb]);
  }
  // the carried decision of env 1 began at step 0: 5 steps, two of them in the first rollout
  EXPECT_EQ(a.durations()[a.slot(1, 0)], 5);
}

}  // namespace
}  // namespace mpyr::rl
