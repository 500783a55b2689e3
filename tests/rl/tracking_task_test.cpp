// TrackingTask on the bundled CMU motion set: reference-state initialisation puts the humanoid on
// its reference (reward 1 before any physics), observations have the documented size, episodes
// end by clip end or the 0.25 m rule, and evaluation mode pins clips to envs.
#include "rl/tracking_task.hpp"

#include <gtest/gtest.h>

#include "engine/mjcf_loader.hpp"
#include "engine/trajectory.hpp"
#include "humanoid/motion_set_file.hpp"
#include "humanoid/trajectory_poses.hpp"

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

// Reference frames laid out per model body for trajectory ghosts: the Pelvis pose lands on the
// model's Pelvis body, the world keeps the identity, and a recorder takes them as a track.
TEST(TrackingTask, ReferencePosesBecomeATrajectoryGhost) {
  Fixture f;
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(f.model);
  humanoid::MotionFrameBatch frames;
  const std::vector<int> clips = {0, 1};
  const std::vector<double> times = {0.5, 0.25};
  f.motions->sample(clips, times, frames);
  std::vector<float> poses(2 * f.model.nbody() * 7);
  humanoid::trajectory_poses(f.model, layout, frames, 2, poses);
  const int pelvis = f.model.find_body("Pelvis");
  for (int e = 0; e < 2; ++e) {
    const float* p = poses.data() + (static_cast<size_t>(e) * f.model.nbody() + pelvis) * 7;
    EXPECT_FLOAT_EQ(p[2], static_cast<float>(frames.at(frames.body_position, 2, e)));
    EXPECT_FLOAT_EQ(p[3], static_cast<float>(frames.at(frames.body_rotation, 0, e)));
    const float* world = poses.data() + static_cast<size_t>(e) * f.model.nbody() * 7;
    EXPECT_FLOAT_EQ(world[3], 1.0f);
  }
  engine::TrajectoryRecorder recorder(f.model, 2, 1.0 / 30.0);
  recorder.capture_reference("reference", poses);
  EXPECT_EQ(recorder.trajectory().references.size(), 1u);
  EXPECT_THROW(recorder.capture_reference("reference", std::span<const float>(poses.data(), 7)), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::rl
