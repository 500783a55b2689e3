// TrackingTask on the bundled CMU motion set: reference-state initialisation puts the humanoid on
// its reference (reward 1 before any physics), observations have the documented size, episodes
// end by clip end or the 0.25 m rule, and evaluation mode pins clips to envs.
#include "rl/tracking_task.hpp"

#include <gtest/gtest.h>

#include "engine/mjcf_loader.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::rl {
namespace {

struct Fixture {
  engine::Model model = engine::load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  std::shared_ptr<const humanoid::MotionLibrary> motions = std::make_shared<const humanoid::MotionLibrary>(
      humanoid::load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), model);
};

TEST(TrackingTask, ReferenceStateInitialisationStartsOnTheReference) {
  Fixture f;
  TrackingTaskConfig config;
  config.seed = 3;
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  HumanoidEnvConfig env_config;
  env_config.num_envs = 32;
  HumanoidEnv env(f.model, env_config, task);
  const VecEnvStep s = env.reset(3);
  ASSERT_EQ(env.obs_dim(), 358 + 576);
  std::vector<float> rewards(32);
  std::vector<uint8_t> terminated(32, 0), truncated(32, 0);
  const std::vector<int32_t> steps(32, 0);
  task->score(env.state(), steps.data(), rewards.data(), terminated.data(), truncated.data());
  for (int e = 0; e < 32; ++e) {
    EXPECT_GT(rewards[e], 0.95f) << "env " << e;  // float state vs double reference: tiny errors only
    EXPECT_EQ(terminated[e], 0);
  }
  // the observation's first entry is the root height, near the clip's pelvis height
  EXPECT_GT(s.observations[0], 0.5f);
}

TEST(TrackingTask, ZeroActionsFallBehindAndTerminate) {
  Fixture f;
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, TrackingTaskConfig{});
  HumanoidEnvConfig env_config;
  env_config.num_envs = 16;
  HumanoidEnv env(f.model, env_config, task);
  env.reset(1);
  std::vector<float> actions(static_cast<size_t>(16) * env.action_dim(), 0.0f);
  for (int t = 0; t < 90; ++t) env.step(actions.data());
  // holding the rest pose does not follow a moving clip: the 0.25 m rule ends episodes
  EXPECT_GT(env.episode_stats().terminated, 0);
  EXPECT_EQ(env.episode_stats().flagged, 0);
}

TEST(TrackingTask, EvaluationModePinsClipsFromTimeZero) {
  Fixture f;
  TrackingTaskConfig config;
  config.fixed_clips = {0, 1, 2};
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  HumanoidEnvConfig env_config;
  env_config.num_envs = 6;
  HumanoidEnv env(f.model, env_config, task);
  env.reset(1);
  for (int e = 0; e < 6; ++e) {
    EXPECT_EQ(task->clip_of(e), e % 3);
    EXPECT_DOUBLE_EQ(task->time_of(e, 0), 0.0);
  }
}

}  // namespace
}  // namespace mpyr::rl
