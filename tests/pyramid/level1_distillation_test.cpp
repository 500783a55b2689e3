// A small closed-loop distillation of level 1 from the committed teacher (f32, so it runs the same
// on every CPU): the reconstruction error falls by a stated factor within a few updates, training
// is bit-identical at one and two threads, and a run saved and resumed from its checkpoint equals
// an uninterrupted one.
#include "pyramid/level1_distillation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <vector>

#include "../rl/bundled_assets.hpp"
#include "engine/batch_state.hpp"
#include "nn/gemm.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid {
namespace {

DistillConfig small_config() {
  DistillConfig config;
  config.encoder_hidden = {64};
  config.prior_hidden = {64};
  config.decoder_hidden = {128, 128};
  config.horizon = 8;
  config.minibatch_size = 256;  // 32 envs of 8 steps: 4 minibatches per update of 128 envs
  config.lr = nn::Schedule::constant(1e-3);
  config.kl_weight = nn::Schedule::constant(0.01);
  config.seed = 5;
  return config;
}

struct DistillSetup {
  engine::Model model = rl::testing_assets::bundled_humanoid();
  rl::GaussianPolicy teacher = rl::GaussianPolicy::load(
      nn::Checkpoint::load(std::string(MPYR_SOURCE_DIR) + "/assets/models/teacher/policy.ckpt"));
  std::unique_ptr<rl::HumanoidEnv> env;

  explicit DistillSetup(int envs = 128) {
    rl::TrackingTaskConfig task;
    task.seed = 5;
    rl::HumanoidEnvConfig env_config;
    env_config.num_envs = envs;
    env_config.physics.gain_scale = 4.0;  // the teacher's gains (humanoid/tracking_gains.hpp)
    env = std::make_unique<rl::HumanoidEnv>(
        model, env_config,
        std::make_shared<rl::TrackingTask>(model, rl::testing_assets::bundled_motions(model),
                                           task));
  }
};

struct Outcome {
  std::vector<float> parameters;
  uint64_t state_hash = 0;
  std::vector<double> reconstruction;
};

Outcome outcome_of(Level1Distillation& learner, const rl::HumanoidEnv& env,
                   std::vector<double> reconstruction) {
  Outcome out;
  LatentLevel& level = learner.model().level(1);
  for (nn::Mlp<float>* net : {&level.encoder(), &level.prior(), &level.decoder()})
    out.parameters.insert(out.parameters.end(), net->parameters().begin(), net->parameters().end());
  out.state_hash = engine::batch_state_hash(env.state());
  out.reconstruction = std::move(reconstruction);
  return out;
}

Outcome distil(int threads, int updates) {
  omp_set_num_threads(threads);
  nn::set_num_threads(threads);
  DistillSetup setup;
  Level1Distillation learner(*setup.env, setup.teacher, small_config());
  std::vector<double> reconstruction;
  for (int i = 0; i < updates; ++i) {
    learner.collect_rollout();
    reconstruction.push_back(learner.update().reconstruction);
  }
  omp_set_num_threads(1);
  nn::set_num_threads(1);
  return outcome_of(learner, *setup.env, reconstruction);
}

TEST(Level1Distillation, ReducesTheActionReconstructionError) {
  const Outcome out = distil(2, 12);
  std::printf("reconstruction over 12 updates: %.4f -> %.4f (factor %.2f)\n",
              out.reconstruction.front(), out.reconstruction.back(),
              out.reconstruction.front() / out.reconstruction.back());
  // measured: 1.43 -> 0.44 (a factor 3.3) over 12 updates (AMD EPYC, f32); required: a factor 2
  EXPECT_LT(out.reconstruction.back(), 0.5 * out.reconstruction.front())
      << "first " << out.reconstruction.front() << ", last " << out.reconstruction.back();
}

TEST(Level1Distillation, IsBitIdenticalAtOneAndTwoThreads) {
  const Outcome one = distil(1, 3), two = distil(2, 3);
  EXPECT_EQ(one.parameters, two.parameters);
  EXPECT_EQ(one.state_hash, two.state_hash);
  EXPECT_EQ(one.reconstruction, two.reconstruction);
}

TEST(Level1Distillation, ResumesBitExactlyFromItsCheckpoint) {
  const Outcome straight = distil(1, 4);
  nn::Checkpoint checkpoint;
  {
    DistillSetup setup;
    Level1Distillation learner(*setup.env, setup.teacher, small_config());
    for (int i = 0; i < 2; ++i) {
      learner.collect_rollout();
      learner.update();
    }
    learner.save(checkpoint);
  }
  DistillSetup setup;
  Level1Distillation learner(*setup.env, setup.teacher, small_config());
  learner.load(checkpoint);
  EXPECT_EQ(learner.iterations(), 2);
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

}  // namespace
}  // namespace mpyr::pyramid
