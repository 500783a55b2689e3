// TrackingTask on the bundled CMU motion set: reference-state initialisation puts the humanoid on
// its reference (reward 1 before any physics), observations have the documented size, episodes
// end by clip end or the 0.25 m rule, evaluation mode pins clips to envs, and the work saved per
// step (references reused across score and observe, only restarted envs recomputed) changes
// nothing.
#include "rl/tracking_task.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "tracking_fixture.hpp"
#include "engine/trajectory.hpp"
#include "humanoid/trajectory_poses.hpp"
#include "nn/checkpoint.hpp"

namespace mpyr::rl {
namespace {

using Fixture = testing_assets::TrackingFixture;
using testing_assets::episode_steps;

TEST(TrackingTask, ReferenceStateInitialisationStartsOnTheReference) {
  Fixture f;
  TrackingTaskConfig config;
  config.seed = 3;
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const std::unique_ptr<HumanoidEnv> owned_env = f.env_for(task, 32);
  HumanoidEnv& env = *owned_env;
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
  const std::unique_ptr<HumanoidEnv> owned_env = f.env_for(task, 16);
  HumanoidEnv& env = *owned_env;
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
  const std::unique_ptr<HumanoidEnv> owned_env = f.env_for(task, 6);
  HumanoidEnv& env = *owned_env;
  env.reset(1);
  for (int e = 0; e < 6; ++e) {
    EXPECT_EQ(task->clip_of(e), e % 3);
    EXPECT_DOUBLE_EQ(task->time_of(e, 0), 0.0);
  }
}

// Clip weights steer the starts, survive a checkpoint round trip, and bad ones are refused.
TEST(TrackingTask, ClipWeightsSteerEpisodeStarts) {
  Fixture f;
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, TrackingTaskConfig{});
  const std::unique_ptr<HumanoidEnv> owned_env = f.env_for(task, 40);
  HumanoidEnv& env = *owned_env;
  const int clips = f.motions->clip_count();
  std::vector<double> only_third(static_cast<size_t>(clips), 0.0);
  only_third[3] = 1.0;
  task->set_clip_weights(only_third);
  env.reset(5);
  for (int e = 0; e < 40; ++e) EXPECT_EQ(task->clip_of(e), 3) << "env " << e;
  nn::Checkpoint checkpoint;
  env.save(checkpoint, "env");
  auto restored = std::make_shared<TrackingTask>(f.model, f.motions, TrackingTaskConfig{});
  const std::unique_ptr<HumanoidEnv> other = f.env_for(restored, 40);
  other->load(checkpoint, "env");
  EXPECT_EQ(restored->clip_weights(), only_third);
  task->set_clip_weights({});  // back to the library's weights: other clips again
  env.reset(5);
  int off_third = 0;
  for (int e = 0; e < 40; ++e) off_third += task->clip_of(e) != 3;
  EXPECT_GT(off_third, 20);
  EXPECT_THROW(task->set_clip_weights(std::vector<double>(static_cast<size_t>(clips) + 1, 1.0)), std::invalid_argument);
  EXPECT_THROW(task->set_clip_weights(std::vector<double>(static_cast<size_t>(clips), 0.0)), std::invalid_argument);
  EXPECT_TRUE(task->clip_weights().empty());  // a refused vector changes nothing
}

// The task reuses the reference that observe() sampled for the next score(), and after episode
// restarts recomputes only the restarted envs (their body frames in packed lanes, their
// reference). After every step, a fresh task on the same state (its episodes loaded from a
// checkpoint of the env) must compute exactly the observations and guide targets the env holds,
// and a fresh task with the episodes of before the step the same rewards for the envs that went
// on. 20 envs: lane blocks of 8 and 16 are partly filled.
TEST(TrackingTask, ReusedAndMaskedComputationsEqualAFreshFullOne) {
  Fixture f;
  TrackingTaskConfig config;
  config.seed = 5;
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const std::unique_ptr<HumanoidEnv> owned_env = f.env_for(task, 20);
  HumanoidEnv& env = *owned_env;
  env.reset(5);
  const int n = env.num_envs(), nu = env.action_dim();
  std::vector<float> actions(static_cast<size_t>(n) * nu), observations(static_cast<size_t>(n) * env.obs_dim());
  std::vector<float> rewards(n), guide(static_cast<size_t>(n) * nu), fresh_guide(guide.size());
  std::vector<uint8_t> terminated(n), truncated(n);
  int restarts = 0;
  for (int t = 0; t < 12; ++t) {
    nn::Checkpoint before, after;
    env.save(before, "env");
    for (size_t i = 0; i < actions.size(); ++i) actions[i] = 0.05f * std::sin(0.37f * static_cast<float>(i) + 0.9f * static_cast<float>(t));
    const VecEnvStep s = env.step(actions.data());
    env.save(after, "env");

    TrackingTask observer(f.model, f.motions, config);
    observer.load(after, "env.task");
    observer.observe(env.state(), episode_steps(after, n).data(), nullptr, observations.data());
    EXPECT_TRUE(std::equal(observations.begin(), observations.end(), s.observations.begin())) << "step " << t;
    task->guide_targets(guide.data());
    observer.guide_targets(fresh_guide.data());
    EXPECT_EQ(guide, fresh_guide) << "step " << t;

    TrackingTask scorer(f.model, f.motions, config);
    scorer.load(before, "env.task");
    std::vector<int32_t> steps = episode_steps(before, n);
    for (int32_t& k : steps) k += 1;
    scorer.score(env.state(), steps.data(), rewards.data(), terminated.data(), truncated.data());
    for (int e = 0; e < n; ++e) {
      if (s.terminated[e] || s.truncated[e]) {
        ++restarts;  // its state is the new episode's now
        continue;
      }
      EXPECT_EQ(rewards[e], s.rewards[e]) << "step " << t << " env " << e;
    }
  }
  EXPECT_GT(restarts, 0);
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
