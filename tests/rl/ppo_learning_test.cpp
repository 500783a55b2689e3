// PPO learns to balance the engine pendulum with mixed decision durations (1, 2 and 3 control
// steps across envs), seeded; two runs with the same seed end with bit-identical parameters.
#include <gtest/gtest.h>

#include <cmath>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "nn/gaussian.hpp"
#include "rl/pendulum_balance.hpp"
#include "rl/ppo.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::rl {
namespace {

PpoConfig test_config(uint64_t seed) {
  PpoConfig config;
  config.seed = seed;
  config.minibatch_size = 512;
  config.actor_hidden = {64, 64};
  config.critic_hidden = {64, 64};
  config.actor_lr = nn::Schedule::constant(3e-4);
  config.critic_lr = nn::Schedule::constant(1e-3);
  config.log_std = -0.7;
  return config;
}

PendulumBalanceConfig env_config() {
  PendulumBalanceConfig config;
  config.num_envs = 64;
  config.durations = {1, 2, 3};
  return config;
}

// Mean over envs of the first episode's return with the policy's mean action, from fresh
// initial states (a seed the training never used).
double evaluate(Ppo& ppo, double* success_rate) {
  PendulumBalance env(env_config());
  VecEnvStep step = env.reset(987654321);
  const int n = env.num_envs();
  std::vector<float> actions(static_cast<size_t>(n));
  std::vector<double> returns(static_cast<size_t>(n), 0.0);
  std::vector<uint8_t> done(static_cast<size_t>(n), 0), survived(static_cast<size_t>(n), 0);
  for (int t = 0; t < env.config().max_episode_steps; ++t) {
    ppo.act_deterministic(step.observations.data(), n, actions.data());
    step = env.step(actions.data());
    for (size_t e = 0; e < static_cast<size_t>(n); ++e) {
      if (done[e]) continue;
      returns[e] += step.rewards[e];
      if (step.terminated[e] || step.truncated[e]) done[e] = 1, survived[e] = step.truncated[e];
    }
  }
  double mean = 0.0, successes = 0.0;
  for (size_t e = 0; e < static_cast<size_t>(n); ++e) mean += returns[e] / n, successes += survived[e];
  *success_rate = successes / n;
  return mean;
}

struct RunResult {
  std::vector<float> actor, critic;
  double eval_return = 0.0, eval_success = 0.0, initial_return = 0.0;
  int64_t env_steps = 0;
};

RunResult train(uint64_t seed, int iterations, bool verbose) {
  PendulumBalance env(env_config());
  Ppo ppo(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(seed));
  RunResult result;
  double unused = 0.0;
  result.initial_return = evaluate(ppo, &unused);
  for (int i = 0; i < iterations; ++i) {
    const PpoUpdateStats stats = ppo.iterate(env);
    result.env_steps += stats.env_steps;
    if (verbose && (i % 10 == 9 || i == iterations - 1)) {
      std::printf("iter %3d  steps %7lld  decisions %5lld  episode return %7.2f (%lld episodes)  "
                  "policy %.4f value %.4f kl %.4f clip %.3f grad %.3f\n",
                  i + 1, static_cast<long long>(result.env_steps), static_cast<long long>(stats.decisions),
                  env.mean_episode_return(), static_cast<long long>(env.episodes()), stats.loss.policy,
                  stats.loss.value, stats.loss.approx_kl, stats.loss.clip_fraction, stats.grad_norm);
      env.clear_episode_stats();
    }
  }
  result.eval_return = evaluate(ppo, &result.eval_success);
  result.actor.assign(ppo.actor().parameters().begin(), ppo.actor().parameters().end());
  result.critic.assign(ppo.critic().parameters().begin(), ppo.critic().parameters().end());
  return result;
}

// Random initial policy: the pole falls within about 40 control steps. The trained policy must
// balance to the 200-step limit from (nearly) every start: return >= 180 of at most 200.
TEST(PpoLearning, BalancesThePendulumWithMixedDecisionDurations) {
  const int iterations = 60;  // 60 x 32 steps x 64 envs = 122,880 control steps
  const auto start = std::chrono::steady_clock::now();
  const RunResult run = train(1, iterations, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("initial eval return %.2f; after %lld control steps (%.1f s): eval return %.2f, success %.3f\n",
              run.initial_return, static_cast<long long>(run.env_steps), seconds, run.eval_return, run.eval_success);
  EXPECT_LT(run.initial_return, 100.0);
  EXPECT_GE(run.eval_return, 180.0);
  EXPECT_GE(run.eval_success, 0.95);
}

TEST(PpoLearning, SameSeedGivesBitIdenticalParameters) {
  const RunResult a = train(7, 4, false);
  const RunResult b = train(7, 4, false);
  const RunResult c = train(8, 4, false);
  ASSERT_EQ(a.actor.size(), b.actor.size());
  EXPECT_EQ(std::memcmp(a.actor.data(), b.actor.data(), a.actor.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(a.critic.data(), b.critic.data(), a.critic.size() * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(a.actor.data(), c.actor.data(), a.actor.size() * sizeof(float)), 0);
}

// The storage keeps the normalised observation each decision was taken from, so before any
// update the actor reproduces the stored log-probabilities (ratio 1 in the first minibatch), and
// only decision times are stored: about (1 + 1/2 + 1/3) / 3 of the env-steps here.
TEST(PpoLearning, StoredDecisionsReproduceTheBehaviourLogProbs) {
  PendulumBalance env(env_config());
  Ppo ppo(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(3));
  ppo.collect_rollout(env);
  const RolloutStorage& storage = ppo.storage();
  const auto completed = storage.completed();
  const int count = static_cast<int>(completed.size());
  const int64_t steps = int64_t{64} * 32;
  EXPECT_GT(count, steps * 0.55);
  EXPECT_LT(count, steps * 0.70);
  std::vector<float> obs(static_cast<size_t>(count) * 3), actions(static_cast<size_t>(count)), log_prob(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    std::memcpy(&obs[static_cast<size_t>(i) * 3], storage.observation(completed[static_cast<size_t>(i)]), 3 * sizeof(float));
    actions[static_cast<size_t>(i)] = storage.action(completed[static_cast<size_t>(i)])[0];
  }
  const float log_std = static_cast<float>(ppo.config().log_std);
  const float* mean = ppo.actor().forward(obs.data(), count);
  nn::gaussian_log_prob<float>({mean, &log_std, true, count, 1}, actions.data(), log_prob.data());
  for (int i = 0; i < count; ++i)
    ASSERT_NEAR(log_prob[static_cast<size_t>(i)], storage.log_probs()[static_cast<size_t>(completed[static_cast<size_t>(i)])], 1e-4) << i;
  const PpoUpdateStats stats = ppo.update();
  EXPECT_EQ(stats.decisions, count);
  EXPECT_EQ(stats.minibatches, 6 * ((count + 511) / 512));
}

// A learner after three iterations of seed 4, and an observation of two envs to act on.
std::unique_ptr<Ppo> trained_three_iterations(PendulumBalance& env) {
  auto ppo = std::make_unique<Ppo>(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(4));
  for (int i = 0; i < 3; ++i) ppo->iterate(env);
  return ppo;
}
const std::vector<float> kTwoObservations = {0.1f, 0.99f, -0.3f, -0.2f, 0.98f, 0.5f};

TEST(PpoLearning, LearnerStateRoundTripsThroughACheckpoint) {
  PendulumBalance env(env_config());
  const std::unique_ptr<Ppo> owned = trained_three_iterations(env);
  Ppo& trained = *owned;
  nn::Checkpoint checkpoint;
  trained.save_learner(checkpoint);
  const std::string path = mpyr::testing::temp_path("mpyr_ppo_learning_test", "learner.ckpt");
  checkpoint.save(path);
  Ppo restored(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(5));
  restored.load_learner(nn::Checkpoint::load(path));
  std::remove(path.c_str());
  EXPECT_EQ(restored.iterations(), 3);
  auto same = [](std::span<const float> a, std::span<const float> b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
  };
  EXPECT_TRUE(same(trained.actor().parameters(), restored.actor().parameters()));
  EXPECT_TRUE(same(trained.critic().parameters(), restored.critic().parameters()));
  const std::vector<float>& obs = kTwoObservations;
  float a[2], b[2];
  trained.act_deterministic(obs.data(), 2, a);
  restored.act_deterministic(obs.data(), 2, b);
  EXPECT_EQ(std::memcmp(a, b, sizeof(a)), 0);  // normaliser statistics restored too
  // A critic of another shape is rejected with the tensor's name.
  PpoConfig other = test_config(4);
  other.critic_hidden = {32};
  Ppo mismatched(env.obs_dim(), env.action_dim(), env.num_envs(), other);
  try {
    mismatched.load_learner(checkpoint);
    FAIL() << "no error for a critic of another shape";
  } catch (const nn::CheckpointError& error) {
    EXPECT_NE(std::string(error.what()).find("ppo.critic"), std::string::npos) << error.what();
  }
}

// A shipped policy holds only what acting needs and acts exactly like the learner it came from.
TEST(PpoLearning, PolicyFileActsLikeTheLearner) {
  PendulumBalance env(env_config());
  const std::unique_ptr<Ppo> owned = trained_three_iterations(env);
  Ppo& trained = *owned;
  nn::Checkpoint policy;
  trained.save_policy(policy);
  EXPECT_FALSE(policy.contains("ppo.critic.w0"));
  EXPECT_FALSE(policy.contains("ppo.actor_adam.m"));
  Ppo restored(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(5));
  restored.load_policy(policy);
  EXPECT_EQ(restored.iterations(), 3);
  const std::vector<float>& obs = kTwoObservations;
  float a[2], b[2];
  trained.act_deterministic(obs.data(), 2, a);
  restored.act_deterministic(obs.data(), 2, b);
  EXPECT_EQ(std::memcmp(a, b, sizeof(a)), 0);
  // load_policy also reads a full learner checkpoint
  nn::Checkpoint learner;
  trained.save_learner(learner);
  Ppo from_learner(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(6));
  from_learner.load_policy(learner);
  from_learner.act_deterministic(obs.data(), 2, b);
  EXPECT_EQ(std::memcmp(a, b, sizeof(a)), 0);
}

// A new run that starts from a policy (train teacher --init-policy) acts like it from the start but
// counts its own iterations from 0, with its own critic.
TEST(PpoLearning, StartingFromAPolicyKeepsTheActorNotTheIterations) {
  PendulumBalance env(env_config());
  const std::unique_ptr<Ppo> owned = trained_three_iterations(env);
  nn::Checkpoint policy;
  owned->save_policy(policy);
  Ppo fine_tuned(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(9));
  Ppo fresh(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(9));
  fine_tuned.start_from_policy(policy);
  EXPECT_EQ(fine_tuned.iterations(), 0);
  const std::vector<float>& obs = kTwoObservations;
  float a[2], b[2], c[2];
  owned->act_deterministic(obs.data(), 2, a);
  fine_tuned.act_deterministic(obs.data(), 2, b);
  fresh.act_deterministic(obs.data(), 2, c);
  EXPECT_EQ(std::memcmp(a, b, sizeof(a)), 0);
  EXPECT_NE(std::memcmp(a, c, sizeof(a)), 0);
  nn::Checkpoint tuned, untouched;
  fine_tuned.save_learner(tuned);
  fresh.save_learner(untouched);
  ASSERT_TRUE(tuned.contains("ppo.critic.w0"));
  EXPECT_EQ(tuned.at("ppo.critic.w0").bytes, untouched.at("ppo.critic.w0").bytes);  // the critic is the fresh one
}

// The adaptive rate moves by 1.5 per minibatch step in the direction the KL asks for, stays in
// [0.01, 100], is logged, and survives a checkpoint round trip.
TEST(PpoLearning, AdaptiveLearningRateFollowsTheKl) {
  PendulumBalance env(env_config());
  PpoConfig shrink = test_config(4);
  shrink.desired_kl = 1e-12;  // every step's KL is above twice this: the factor only shrinks
  Ppo a(env.obs_dim(), env.action_dim(), env.num_envs(), shrink);
  // The first minibatch of the first update has KL exactly 0 (every ratio is 1), so the factor
  // first grows once, then shrinks at each of the other steps, down to the clamp.
  const PpoUpdateStats first_update = a.iterate(env);
  const int m = first_update.minibatches;
  ASSERT_GT(m, 2);
  EXPECT_DOUBLE_EQ(first_update.lr_factor, std::max(0.01, std::pow(1.5, 2 - m)));
  for (int i = 0; i < 20; ++i) a.iterate(env);
  EXPECT_DOUBLE_EQ(a.lr_factor(), 0.01);  // clamped

  PpoConfig grow = test_config(4);
  grow.desired_kl = 1e3;  // every KL is below half of this: the factor only grows
  Ppo b(env.obs_dim(), env.action_dim(), env.num_envs(), grow);
  const PpoUpdateStats first = b.iterate(env);
  EXPECT_DOUBLE_EQ(first.lr_factor, std::min(100.0, std::pow(1.5, first.minibatches)));

  nn::Checkpoint checkpoint;
  a.save_learner(checkpoint);
  Ppo restored(env.obs_dim(), env.action_dim(), env.num_envs(), shrink);
  restored.load_learner(checkpoint);
  EXPECT_DOUBLE_EQ(restored.lr_factor(), 0.01);

  Ppo fixed(env.obs_dim(), env.action_dim(), env.num_envs(), test_config(4));  // desired_kl 0: off
  EXPECT_DOUBLE_EQ(fixed.iterate(env).lr_factor, 1.0);
}

}  // namespace
}  // namespace mpyr::rl
