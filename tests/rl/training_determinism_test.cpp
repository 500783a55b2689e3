// Training the tracking teacher is a pure function of the seed: two PPO iterations on the tracking
// task (imitation warm start on) give bit-identical parameters, optimiser moments and env state at
// one and at two threads, in the bf16 matmul mode the teacher config uses and in f32 (nn::gemm's
// fixed row parts; oneDNN's own threading would split the weight-gradient reductions by thread
// count, docs/nn.md).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <vector>

#include "bundled_assets.hpp"
#include "engine/batch_state.hpp"
#include "nn/gemm.hpp"
#include "nn/gemm_bf16.hpp"
#include "rl/ppo.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::rl {
namespace {

struct Outcome {
  std::vector<float> actor, critic;
  uint64_t state_hash = 0;
  double policy_loss = 0.0;
};

Outcome train(int threads, nn::MatmulPrecision precision) {
  omp_set_num_threads(threads);
  nn::set_num_threads(threads);
  const engine::Model model = testing_assets::bundled_humanoid();
  const auto motions = testing_assets::bundled_motions(model);
  TrackingTaskConfig task_config;
  task_config.seed = 3;
  HumanoidEnvConfig env_config;
  env_config.num_envs = 520;  // 32 full lane blocks and a partial one
  env_config.physics.gain_scale = 4.0;
  HumanoidEnv env(model, env_config, std::make_shared<TrackingTask>(model, motions, task_config));
  PpoConfig config;
  config.horizon = 8;
  config.epochs = 2;
  config.minibatch_size = 4096;  // the teacher's minibatch: deep weight-gradient reductions
  config.actor_hidden = {256, 256};
  config.critic_hidden = {256, 256};
  config.actor_lr = nn::Schedule::constant(3e-4);
  config.critic_lr = nn::Schedule::constant(3e-4);
  config.imitation_coef = nn::Schedule::linear(1.0, 0.0, 2);
  config.matmul_precision = precision;
  config.seed = 3;
  Ppo ppo(env.obs_dim(), env.action_dim(), env.num_envs(), config);
  Outcome out;
  for (int i = 0; i < 2; ++i) out.policy_loss = ppo.iterate(env).loss.policy;
  out.actor.assign(ppo.actor().parameters().begin(), ppo.actor().parameters().end());
  out.critic.assign(ppo.critic().parameters().begin(), ppo.critic().parameters().end());
  out.state_hash = engine::batch_state_hash(env.state());
  omp_set_num_threads(1);
  nn::set_num_threads(1);
  return out;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void expect_thread_count_invariant(nn::MatmulPrecision precision) {
  const Outcome one = train(1, precision), two = train(2, precision), again = train(1, precision);
  EXPECT_TRUE(same_bits(one.actor, again.actor)) << "not even repeatable at one thread";
  EXPECT_TRUE(same_bits(one.actor, two.actor));
  EXPECT_TRUE(same_bits(one.critic, two.critic));
  EXPECT_EQ(one.state_hash, two.state_hash);
  EXPECT_EQ(one.policy_loss, two.policy_loss);
  EXPECT_NE(one.policy_loss, 0.0);  // it did train
}

TEST(TrainingDeterminism, Bf16TeacherUpdatesAreIdenticalAtOneAndTwoThreads) {
  if (!nn::bf16_gemm_available()) GTEST_SKIP() << "no native bf16 matmul on this CPU";
  expect_thread_count_invariant(nn::MatmulPrecision::BF16);
}

TEST(TrainingDeterminism, F32TeacherUpdatesAreIdenticalAtOneAndTwoThreads) {
  expect_thread_count_invariant(nn::MatmulPrecision::F32);
}

}  // namespace
}  // namespace mpyr::rl
