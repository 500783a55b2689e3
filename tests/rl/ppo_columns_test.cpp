// Decisions whose columns do not all take effect (VecEnvStep::decision_columns, a residual
// interface's held coarse residuals): PPO scores their likelihood over the columns in effect, so
// a column that never takes effect gets no gradient and its actor outputs keep their initial
// weights exactly, while the same column in effect does learn; a column in effect on some
// decisions learns from those.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "rl/ppo.hpp"

namespace mpyr::rl {
namespace {

// Two actions, column 0 rewarded for being near 0.5 and column 1 for being near -0.5;
// column 1 takes effect on every `column1_every`-th decision of an env (never when 0), or on all
// when `report` is false (no decision_columns given).
class TwoColumnEnv final : public VecEnv {
 public:
  TwoColumnEnv(int envs, int column1_every, bool report)
      : envs_(envs),
        every_(column1_every),
        report_(report),
        obs_(envs * 2),
        rewards_(envs),
        flags_(envs, 0),
        decide_(envs, 1),
        columns_(envs * 2, 1),
        steps_(envs, 0) {}
  int num_envs() const override { return envs_; }
  int obs_dim() const override { return 2; }
  int action_dim() const override { return 2; }
  VecEnvStep reset(uint64_t) override {
    for (int e = 0; e < envs_; ++e) {
      obs_[2 * e] = 0.1f * static_cast<float>(e % 5);
      obs_[2 * e + 1] = 1.0f;
    }
    update_columns();
    return view();
  }
  VecEnvStep step(const float* actions) override {
    for (int e = 0; e < envs_; ++e) {
      const bool column1 = columns_[2 * e + 1] != 0;
      const float a0 = actions[2 * e], a1 = actions[2 * e + 1];
      rewards_[e] = -(a0 - 0.5f) * (a0 - 0.5f) - (column1 ? (a1 + 0.5f) * (a1 + 0.5f) : 0.0f);
      steps_[e] += 1;
    }
    update_columns();
    return view();
  }

 private:
  void update_columns() {
    for (int e = 0; e < envs_; ++e)
      columns_[2 * e + 1] = !report_ || (every_ > 0 && steps_[e] % every_ == 0);
  }
  VecEnvStep view() const {
    VecEnvStep s{obs_, rewards_, flags_, flags_, obs_, decide_};
    if (report_) s.decision_columns = columns_;
    return s;
  }
  int envs_, every_;
  bool report_;
  std::vector<float> obs_, rewards_;
  std::vector<uint8_t> flags_, decide_, columns_;
  std::vector<int> steps_;
};

PpoConfig small_config() {
  PpoConfig config;
  config.horizon = 8;
  config.epochs = 2;
  config.minibatch_size = 64;
  config.actor_hidden = {16};
  config.critic_hidden = {16};
  config.log_std = -1.0;
  config.actor_lr = nn::Schedule::constant(1e-2);
  config.seed = 3;
  return config;
}

// The actor's output-layer weights and bias of column `column` after `iterations` updates, and
// before them.
std::pair<std::vector<float>, std::vector<float>> column_parameters(TwoColumnEnv& env, int column,
                                                                    int iterations) {
  Ppo ppo(2, 2, env.num_envs(), small_config());
  auto snapshot = [&] {
    const nn::Mlp<float>& actor = ppo.policy().actor();
    const int last = actor.num_layers() - 1, in = actor.layer_in(last);
    std::vector<float> values;
    for (int i = 0; i < in; ++i) values.push_back(actor.weight(last)[i * 2 + column]);
    values.push_back(actor.bias(last)[column]);
    return values;
  };
  const std::vector<float> before = snapshot();
  for (int i = 0; i < iterations; ++i) ppo.iterate(env);
  return {before, snapshot()};
}

TEST(PpoColumns, AColumnThatNeverTakesEffectGetsNoGradient) {
  TwoColumnEnv never(32, 0, true);
  const auto [before, after] = column_parameters(never, 1, 5);
  EXPECT_EQ(before, after);
  // column 0 does learn in the same run
  TwoColumnEnv again(32, 0, true);
  const auto [before0, after0] = column_parameters(again, 0, 5);
  EXPECT_NE(before0, after0);
}

TEST(PpoColumns, TheSameColumnInEffectLearns) {
  TwoColumnEnv all(32, 0, false);  // no decision_columns: every column counts
  const auto [before, after] = column_parameters(all, 1, 5);
  EXPECT_NE(before, after);
  TwoColumnEnv sometimes(32, 4, true);  // in effect on every 4th decision
  const auto [before4, after4] = column_parameters(sometimes, 1, 5);
  EXPECT_NE(before4, after4);
}

}  // namespace
}  // namespace mpyr::rl
