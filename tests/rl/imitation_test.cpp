// Auxiliary imitation: the loss and its gradient (hand-computed values, finite differences), PPO
// learning a guide with no reward at all, and the tracking task's guide actions, which must be
// the actions whose PD targets are the reference pose of the next control step.
#include "rl/imitation_loss.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bundled_assets.hpp"
#include "humanoid/hinge_layout.hpp"
#include "nn/gaussian.hpp"
#include "nn/random.hpp"
#include "rl/ppo.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::rl {
namespace {

// B = 2, A = 2, sigma = (1, 2): L = (1/2) [ (1/2)(1 + 4/4) + (1/2)(1 + 1/4) ] = 0.8125.
TEST(ImitationLoss, HandComputedTinyBatch) {
  const double mean[4] = {1, 2, 0, 0}, guide[4] = {0, 0, 1, 1}, log_std[2] = {0.0, std::log(2.0)};
  double d_mean[4] = {10, 10, 10, 10};  // the gradient is added to what is there
  const ImitationTerms t = imitation_loss<double>(2, 2, mean, log_std, guide, 3.0, d_mean);
  EXPECT_NEAR(t.loss, 0.8125, 1e-12);
  EXPECT_NEAR(t.rms_error, std::sqrt(7.0 / 4.0), 1e-12);
  // coef / B * diff / sigma^2
  EXPECT_NEAR(d_mean[0], 10 + 1.5 * 1.0, 1e-12);
  EXPECT_NEAR(d_mean[1], 10 + 1.5 * 2.0 / 4.0, 1e-12);
  EXPECT_NEAR(d_mean[2], 10 - 1.5 * 1.0, 1e-12);
  EXPECT_NEAR(d_mean[3], 10 - 1.5 * 1.0 / 4.0, 1e-12);
}

TEST(ImitationLoss, GradientMatchesFiniteDifferences) {
  const int batch = 5, dim = 3;
  nn::Random rng(7, 1);
  std::vector<double> mean(batch * dim), guide(batch * dim), log_std = {-1.0, 0.3, -2.9};
  nn::fill_standard_normal(mean.data(), batch * dim, rng);
  nn::fill_standard_normal(guide.data(), batch * dim, rng);
  std::vector<double> grad(batch * dim, 0.0), unused(batch * dim, 0.0);
  imitation_loss<double>(batch, dim, mean.data(), log_std.data(), guide.data(), 0.7, grad.data());
  for (size_t i = 0; i < mean.size(); ++i) {
    const double saved = mean[i], h = 1e-6;
    mean[i] = saved + h;
    const double plus = 0.7 * imitation_loss<double>(batch, dim, mean.data(), log_std.data(), guide.data(), 0.0, unused.data()).loss;
    mean[i] = saved - h;
    const double minus = 0.7 * imitation_loss<double>(batch, dim, mean.data(), log_std.data(), guide.data(), 0.0, unused.data()).loss;
    mean[i] = saved;
    EXPECT_NEAR(grad[i], (plus - minus) / (2 * h), 1e-6 * std::max(1.0, std::fabs(grad[i]))) << "entry " << i;
  }
  for (double g : unused) EXPECT_EQ(g, 0.0);  // coef 0 adds nothing
}

// Observations are random, the reward is always 0 and the guide is a fixed linear map of the
// observation: only the imitation term can move the actor, so it must learn the map.
class GuidedNoRewardEnv final : public VecEnv {
 public:
  explicit GuidedNoRewardEnv(bool with_guide) : with_guide_(with_guide) {}
  int num_envs() const override { return kEnvs; }
  int obs_dim() const override { return kObs; }
  int action_dim() const override { return kActions; }
  VecEnvStep reset(uint64_t seed) override {
    seed_ = seed;
    step_ = 0;
    draw();
    return view();
  }
  VecEnvStep step(const float*) override {
    ++step_;
    draw();
    return view();
  }
  // guide[a] = 0.5 * obs[a] - 0.25 * obs[a + 1]
  static float guide_of(const float* obs, int a) { return 0.5f * obs[a] - 0.25f * obs[a + 1]; }

 private:
  static constexpr int kEnvs = 64, kObs = 3, kActions = 2;
  void draw() {
    nn::Random rng(seed_, static_cast<uint64_t>(step_));
    nn::fill_standard_normal(obs_.data(), static_cast<int64_t>(obs_.size()), rng);
    for (int e = 0; e < kEnvs; ++e)
      for (int a = 0; a < kActions; ++a) guide_[e * kActions + a] = guide_of(obs_.data() + e * kObs, a);
  }
  VecEnvStep view() const {
    VecEnvStep s{obs_, rewards_, zeros_, zeros_, obs_, ones_};
    if (with_guide_) s.guide_actions = guide_;
    return s;
  }
  bool with_guide_;
  uint64_t seed_ = 0;
  int step_ = 0;
  std::vector<float> obs_ = std::vector<float>(kEnvs * kObs), guide_ = std::vector<float>(kEnvs * kActions),
                     rewards_ = std::vector<float>(kEnvs, 0.0f);
  std::vector<uint8_t> zeros_ = std::vector<uint8_t>(kEnvs, 0), ones_ = std::vector<uint8_t>(kEnvs, 1);
};

PpoConfig small_config() {
  PpoConfig config;
  config.horizon = 8;
  config.epochs = 4;
  config.minibatch_size = 128;
  config.actor_hidden = {32};
  config.critic_hidden = {32};
  config.actor_lr = nn::Schedule::constant(3e-3);
  config.critic_lr = nn::Schedule::constant(1e-3);
  config.log_std = -1.0;
  config.imitation_coef = nn::Schedule::constant(1.0);
  config.seed = 5;
  return config;
}

TEST(PpoImitation, ActorLearnsTheGuideWithoutAnyReward) {
  GuidedNoRewardEnv env(true);
  Ppo ppo(env.obs_dim(), env.action_dim(), env.num_envs(), small_config());
  const double first = ppo.iterate(env).imitation.rms_error;
  double last = first;
  for (int i = 0; i < 60; ++i) last = ppo.iterate(env).imitation.rms_error;
  EXPECT_GT(first, 0.2);
  EXPECT_LT(last, 0.1 * first) << "first " << first << ", last " << last;
  // and the deterministic policy reproduces the map on fresh observations
  const float obs[3] = {0.8f, -0.4f, 1.2f};
  float action[2];
  ppo.act_deterministic(obs, 1, action);
  EXPECT_NEAR(action[0], GuidedNoRewardEnv::guide_of(obs, 0), 0.1);
  EXPECT_NEAR(action[1], GuidedNoRewardEnv::guide_of(obs, 1), 0.1);
}

TEST(PpoImitation, RefusesAnEnvWithoutGuideActions) {
  GuidedNoRewardEnv env(false);
  Ppo ppo(env.obs_dim(), env.action_dim(), env.num_envs(), small_config());
  EXPECT_THROW(ppo.collect_rollout(env), std::invalid_argument);
}

TEST(TrackingGuide, GuideActionsTargetTheNextReferencePose) {
  const engine::Model model = testing_assets::bundled_humanoid();
  const auto motions = testing_assets::bundled_motions(model);
  auto task = std::make_shared<TrackingTask>(model, motions, TrackingTaskConfig{});
  HumanoidEnvConfig config;
  config.num_envs = 16;
  HumanoidEnv env(model, config, task);
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  const PdActionMap map = PdActionMap::from_model(model);
  VecEnvStep s = env.reset(2);
  std::vector<int32_t> step(16, 0);
  for (int t = 0; t < 5; ++t) {
    ASSERT_EQ(s.guide_actions.size(), static_cast<size_t>(16) * env.action_dim());
    // the reference each env tracks at its next control step
    std::vector<int> clips(16);
    std::vector<double> times(16);
    for (int e = 0; e < 16; ++e) {
      clips[e] = task->clip_of(e);
      times[e] = task->time_of(e, step[e] + 1);
    }
    humanoid::MotionFrameBatch next;
    motions->sample(clips, times, next);
    int compared = 0;
    for (int e = 0; e < 16; ++e) {
      for (int h = 0; h < humanoid::kHingeCount; ++h) {
        const int u = layout.actuator[h];
        const double want = next.at(next.hinge_angle, h, e) + model.qpos0[layout.qpos[h]];
        const float a = s.guide_actions[static_cast<size_t>(e) * env.action_dim() + u];
        if (std::fabs(a) >= 1.0f) continue;  // the reference lies outside the action range: clamped
        EXPECT_NEAR(map.target(u, a), want, 1e-5) << "env " << e << " hinge " << h;
        ++compared;
      }
    }
    EXPECT_GT(compared, 16 * 60);
    s = env.step(s.guide_actions.data());
    for (int e = 0; e < 16; ++e) step[e] = (s.terminated[e] || s.truncated[e]) ? 0 : step[e] + 1;
  }
}

}  // namespace
}  // namespace mpyr::rl
