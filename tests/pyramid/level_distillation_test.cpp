// A small closed-loop distillation of level 2 over a frozen (untrained, seeded) level 1 on the
// bundled clips: the child-latent reconstruction error falls within a few updates, training is
// bit-identical at one and two threads, a resumed run equals an uninterrupted one, and blocks
// respect episode starts (no AR(1) pair across one).
#include "pyramid/level_distillation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../rl/bundled_assets.hpp"
#include "engine/batch_state.hpp"
#include "nn/gemm.hpp"

namespace mpyr::pyramid {
namespace {

struct Level2Setup {
  engine::Model model = rl::testing_assets::bundled_humanoid();
  std::shared_ptr<rl::TrackingTask> task;
  std::unique_ptr<rl::HumanoidEnv> env;

  Level2Setup() {
    rl::TrackingTaskConfig task_config;
    task_config.seed = 7;
    task = std::make_shared<rl::TrackingTask>(model, rl::testing_assets::bundled_motions(model),
                                              task_config);
    rl::HumanoidEnvConfig env_config;
    env_config.num_envs = 64;
    env_config.physics.gain_scale = 4.0;
    env = std::make_unique<rl::HumanoidEnv>(model, env_config, task);
  }

  // a frozen level 1: seeded networks, statistics of the start observations
  PyramidModel lower() {
    LevelSpec spec;
    LatentLevel level1(spec, LevelSizes{{64}, {64}, {64}});
    level1.init(3);
    const rl::VecEnvStep step = env->reset(7);
    level1.update_statistics(step.observations.data(), env->num_envs());
    PyramidModel pyramid;
    pyramid.add_level(std::move(level1));
    return pyramid;
  }
};

// small networks and rollouts for a temporal level
DistillConfig small_config(int level) {
  DistillConfig config = defaults_for(level);
  config.encoder_hidden = {64};
  config.prior_hidden = {64};
  config.decoder_hidden = {64, 64};
  config.horizon = 10;
  config.minibatch_size = 160;  // 16 envs of 10 steps
  config.lr = nn::Schedule::constant(2e-3);
  config.seed = 7;
  return config;
}

DistillConfig level2_config() { return small_config(2); }

struct Outcome {
  std::vector<float> parameters;
  uint64_t state_hash = 0;
  std::vector<double> reconstruction;
};

Outcome outcome_of(LevelDistillation& learner, const rl::HumanoidEnv& env,
                   std::vector<double> reconstruction) {
  Outcome out;
  LatentLevel& level = learner.model().level(2);
  for (nn::Mlp<float>* net : {&level.encoder(), &level.prior(), &level.decoder()})
    out.parameters.insert(out.parameters.end(), net->parameters().begin(), net->parameters().end());
  out.state_hash = engine::batch_state_hash(env.state());
  out.reconstruction = std::move(reconstruction);
  return out;
}

Outcome distil(int threads, int updates) {
  omp_set_num_threads(threads);
  nn::set_num_threads(threads);
  Level2Setup setup;
  LevelDistillation learner(*setup.env, *setup.task, setup.lower(), level2_config());
  std::vector<double> reconstruction;
  for (int i = 0; i < updates; ++i) {
    learner.collect_rollout();
    reconstruction.push_back(learner.update().reconstruction);
  }
  omp_set_num_threads(1);
  nn::set_num_threads(1);
  return outcome_of(learner, *setup.env, reconstruction);
}

TEST(LevelDistillation, ReducesTheChildLatentReconstructionError) {
  const Outcome out = distil(2, 15);
  std::printf("level-2 reconstruction over 15 updates: %.4f -> %.4f (factor %.2f)\n",
              out.reconstruction.front(), out.reconstruction.back(),
              out.reconstruction.front() / out.reconstruction.back());
  EXPECT_LT(out.reconstruction.back(), 0.5 * out.reconstruction.front());
}

TEST(LevelDistillation, IsBitIdenticalAtOneAndTwoThreads) {
  const Outcome one = distil(1, 3), two = distil(2, 3);
  EXPECT_EQ(one.parameters, two.parameters);
  EXPECT_EQ(one.state_hash, two.state_hash);
  EXPECT_EQ(one.reconstruction, two.reconstruction);
}

TEST(LevelDistillation, ResumesBitExactlyFromItsCheckpoint) {
  const Outcome straight = distil(1, 4);
  nn::Checkpoint checkpoint;
  {
    Level2Setup setup;
    LevelDistillation learner(*setup.env, *setup.task, setup.lower(), level2_config());
    for (int i = 0; i < 2; ++i) {
      learner.collect_rollout();
      learner.update();
    }
    learner.save(checkpoint);
  }
  Level2Setup setup;
  LevelDistillation learner(*setup.env, *setup.task, setup.lower(), level2_config());
  learner.load(checkpoint);
  std::vector<double> reconstruction = {straight.reconstruction[0], straight.reconstruction[1]};
  for (int i = 0; i < 2; ++i) {
    learner.collect_rollout();
    reconstruction.push_back(learner.update().reconstruction);
  }
  const Outcome resumed = outcome_of(learner, *setup.env, reconstruction);
  EXPECT_EQ(resumed.parameters, straight.parameters);
  EXPECT_EQ(resumed.state_hash, straight.state_hash);
  EXPECT_EQ(resumed.reconstruction, straight.reconstruction);
}

TEST(LevelDistillation, BlocksCoverTheRolloutAndEpisodeStartsCutThem) {
  Level2Setup setup;
  LevelDistillation learner(*setup.env, *setup.task, setup.lower(), level2_config());
  learner.collect_rollout();
  const auto& stats = learner.rollout_stats();
  // every env starts 2 blocks in 10 steps, more when an episode ends inside one; D2 decodes every
  // step
  EXPECT_GE(stats.blocks, 2 * 64);
  EXPECT_EQ(stats.children, 10 * 64);
  EXPECT_GT(setup.env->episode_stats().episodes, 0)
      << "an untrained level 1 should end some episodes";
  EXPECT_GT(stats.blocks, 2 * 64) << "episode ends inside blocks start new ones";
}

}  // namespace
}  // namespace mpyr::pyramid

namespace mpyr::pyramid {
namespace {

// The appendix's action term through the frozen D1: off by default (reported 0); on, it needs the
// teacher, which labels each step, and it is reported (its gradient: vae_trainer_test.cpp).
TEST(LevelDistillation, ActionTermThroughTheFrozenD1) {
  Level2Setup setup;
  rl::GaussianPolicy teacher = rl::GaussianPolicy::load(
      nn::Checkpoint::load(std::string(MPYR_SOURCE_DIR) + "/assets/models/teacher/policy.ckpt"));
  DistillConfig config = level2_config();
  config.action_weight = 1.0;
  EXPECT_THROW(LevelDistillation(*setup.env, *setup.task, setup.lower(), config),
               std::invalid_argument);
  LevelDistillation learner(*setup.env, *setup.task, setup.lower(), config, &teacher);
  std::vector<double> action;
  for (int i = 0; i < 10; ++i) {
    learner.collect_rollout();
    action.push_back(learner.update().action);
  }
  std::printf("action term over 10 updates: %.4f -> %.4f\n", action.front(), action.back());
  for (const double a : action) EXPECT_TRUE(a > 0.0 && std::isfinite(a)) << a;

  Level2Setup plain_setup;
  LevelDistillation plain(*plain_setup.env, *plain_setup.task, plain_setup.lower(),
                          level2_config());
  plain.collect_rollout();
  EXPECT_EQ(plain.update().action, 0.0);
}

}  // namespace
}  // namespace mpyr::pyramid

namespace mpyr::pyramid {
namespace {

// Level 3's action term over the committed pyramid's frozen levels 1 and 2: every control step is
// an action row under its z2 child (D2 at the step's phase, then D1), labelled by the teacher.
TEST(LevelDistillation, LevelThreeActionTermThroughTheFrozenD2AndD1) {
  Level2Setup setup;
  rl::GaussianPolicy teacher = rl::GaussianPolicy::load(
      nn::Checkpoint::load(std::string(MPYR_SOURCE_DIR) + "/assets/models/teacher/policy.ckpt"));
  const std::string pyramid = std::string(MPYR_SOURCE_DIR) + "/assets/models/pyramid/pyramid.ckpt";
  DistillConfig config = small_config(3);
  config.action_weight = 1.0;
  LevelDistillation learner(*setup.env, *setup.task, PyramidModel::load(std::filesystem::path(pyramid), 2), config,
                            &teacher);
  std::vector<double> action;
  for (int i = 0; i < 3; ++i) {
    learner.collect_rollout();
    action.push_back(learner.update().action);
  }
  std::printf("level-3 action term over 3 updates: %.4f -> %.4f\n", action.front(), action.back());
  for (const double a : action) EXPECT_TRUE(a > 0.0 && std::isfinite(a)) << a;
  // the frozen levels under the trained one are unchanged by the term's backward pass
  const PyramidModel committed = PyramidModel::load(std::filesystem::path(pyramid), 2);
  for (int l = 1; l <= 2; ++l) {
    const auto& before = committed.level(l).decoder().parameters();
    const auto& after = learner.model().level(l).decoder().parameters();
    EXPECT_TRUE(std::equal(before.begin(), before.end(), after.begin(), after.end())) << "level " << l;
  }
}

}  // namespace
}  // namespace mpyr::pyramid
