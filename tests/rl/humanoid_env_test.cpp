// HumanoidEnv with the StandTask: action scaling from the joint ranges, automatic resets on
// termination and truncation, determinism of whole rollouts, and PPO iterating on it.
#include "rl/humanoid_env.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bundled_assets.hpp"
#include "rl/ppo.hpp"
#include "rl/stand_task.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::rl {
namespace {

TEST(PdActionMap, ScalesFollowPhcRule) {
  const engine::Model model = testing_assets::bundled_humanoid();
  const PdActionMap map = PdActionMap::from_model(model);
  ASSERT_EQ(map.size(), 69);
  const int hip_x = model.find_joint("L_Hip_x"), knee_y = model.find_joint("L_Knee_y");
  const int torso_z = model.find_joint("Torso_z");
  auto actuator_of = [&](int joint) {
    for (int u = 0; u < model.nu(); ++u)
      if (model.actuator_joint[u] == joint) return u;
    return -1;
  };
  // hips +-90 deg: 1.2 * pi/2; knee: the body's largest range is +-180 deg -> capped at pi (the
  // small +-5.6 deg y/z ranges share it); torso +-60 deg: 1.2 * pi/3.
  EXPECT_NEAR(map.scale[actuator_of(hip_x)], 1.2 * std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(map.scale[actuator_of(knee_y)], std::numbers::pi, 1e-9);
  EXPECT_NEAR(map.scale[actuator_of(torso_z)], 1.2 * std::numbers::pi / 3, 1e-9);
  EXPECT_DOUBLE_EQ(map.target(actuator_of(hip_x), 2.0f), map.target(actuator_of(hip_x), 1.0f));  // clipped
  EXPECT_DOUBLE_EQ(map.target(actuator_of(hip_x), 0.0f), 0.0);
}

TEST(HumanoidEnv, ResetsEndedEpisodesAndCountsThem) {
  const engine::Model model = testing_assets::bundled_humanoid();
  HumanoidEnvConfig config;
  config.num_envs = 32;
  config.max_episode_steps = 20;
  HumanoidEnv env(model, config, std::make_shared<StandTask>(model, 3));
  VecEnvStep s = env.reset(1);
  ASSERT_EQ(env.obs_dim(), 149);
  std::vector<float> actions(static_cast<size_t>(env.num_envs()) * env.action_dim(), 0.0f);
  int truncations = 0;
  for (int t = 0; t < 45; ++t) {
    s = env.step(actions.data());
    for (int e = 0; e < env.num_envs(); ++e) {
      truncations += s.truncated[e];
      if (s.truncated[e] || s.terminated[e]) {
        // the new episode starts near the rest height, the final observation is the old one
        EXPECT_GT(s.observations[static_cast<size_t>(e) * env.obs_dim()], 0.85f);
      }
    }
  }
  // holding the rest pose, every env survives 20 steps and is truncated twice in 45 steps
  EXPECT_EQ(truncations, 2 * env.num_envs());
  EXPECT_EQ(env.episode_stats().episodes, 2 * env.num_envs());
  EXPECT_EQ(env.episode_stats().flagged, 0);
  EXPECT_NEAR(env.episode_stats().length_sum / env.episode_stats().episodes, 20.0, 1e-9);
}

TEST(HumanoidEnv, SameSeedSameRollout) {
  const engine::Model model = testing_assets::bundled_humanoid();
  HumanoidEnvConfig config;
  config.num_envs = 16;
  auto run = [&](uint64_t seed) {
    HumanoidEnv env(model, config, std::make_shared<StandTask>(model, seed));
    env.reset(seed);
    std::vector<float> actions(static_cast<size_t>(env.num_envs()) * env.action_dim());
    VecEnvStep s{};
    for (int t = 0; t < 30; ++t) {
      for (size_t i = 0; i < actions.size(); ++i) actions[i] = 0.3f * std::sin(0.1f * t + static_cast<float>(i));
      s = env.step(actions.data());
    }
    return std::vector<float>(s.observations.begin(), s.observations.end());
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(HumanoidEnv, PpoIteratesOnTheHumanoid) {
  const engine::Model model = testing_assets::bundled_humanoid();
  HumanoidEnvConfig config;
  config.num_envs = 32;
  HumanoidEnv env(model, config, std::make_shared<StandTask>(model, 1));
  PpoConfig ppo_config;
  ppo_config.actor_hidden = {64, 64};
  ppo_config.critic_hidden = {64, 64};
  ppo_config.horizon = 8;
  ppo_config.minibatch_size = 128;
  ppo_config.epochs = 2;
  Ppo ppo(env.obs_dim(), env.action_dim(), env.num_envs(), ppo_config);
  for (int i = 0; i < 2; ++i) {
    const PpoUpdateStats stats = ppo.iterate(env);
    EXPECT_TRUE(std::isfinite(stats.loss.policy));
    EXPECT_TRUE(std::isfinite(stats.loss.value));
  }
  EXPECT_EQ(ppo.iterations(), 2);
}

// A run checkpointed after two iterations and resumed in fresh objects ends bit-identical to an
// uninterrupted run of four: learner, environment and task state all round-trip.
TEST(HumanoidEnv, ResumeFromCheckpointIsBitExact) {
  const engine::Model model = testing_assets::bundled_humanoid();
  HumanoidEnvConfig config;
  config.num_envs = 16;
  config.max_episode_steps = 12;  // several resets inside the run
  PpoConfig ppo_config;
  ppo_config.actor_hidden = {32};
  ppo_config.critic_hidden = {32};
  ppo_config.horizon = 8;
  ppo_config.minibatch_size = 64;
  ppo_config.epochs = 2;
  auto make_env = [&] { return HumanoidEnv(model, config, std::make_shared<StandTask>(model, 4)); };

  HumanoidEnv straight_env = make_env();
  Ppo straight(straight_env.obs_dim(), straight_env.action_dim(), config.num_envs, ppo_config);
  for (int i = 0; i < 4; ++i) straight.iterate(straight_env);

  const std::string path = mpyr::testing::temp_path("mpyr_humanoid_env_test", "resume.ckpt");
  {
    HumanoidEnv env = make_env();
    Ppo first(env.obs_dim(), env.action_dim(), config.num_envs, ppo_config);
    for (int i = 0; i < 2; ++i) first.iterate(env);
    nn::Checkpoint checkpoint;
    first.save_learner(checkpoint);
    env.save(checkpoint, "env");
    checkpoint.save(path);
  }
  HumanoidEnv resumed_env = make_env();
  Ppo resumed(resumed_env.obs_dim(), resumed_env.action_dim(), config.num_envs, ppo_config);
  const nn::Checkpoint loaded = nn::Checkpoint::load(path);
  resumed.load_learner(loaded);
  resumed_env.load(loaded, "env");
  resumed.resume(resumed_env.current());
  for (int i = 0; i < 2; ++i) resumed.iterate(resumed_env);

  const auto a = straight.actor().parameters(), b = resumed.actor().parameters();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  EXPECT_EQ(engine::batch_state_hash(straight_env.state()), engine::batch_state_hash(resumed_env.state()));
  EXPECT_EQ(straight_env.episode_stats().episodes > 0, true);
}

}  // namespace
}  // namespace mpyr::rl
