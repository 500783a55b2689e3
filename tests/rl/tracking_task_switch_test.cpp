// Transitions in the tracking task (rl/reference_switch.hpp): anchoring against a hand-computed
// quarter turn; a planned switch lands on the frame closest to the pose at the switch (against a
// brute-force search) with its root under the old reference's root and facing the same way;
// switching episodes change clip inside the configured window and their reference stays
// continuous in position and heading; and a task loaded from a checkpoint mid-episode computes
// exactly what the running one does, switches and reference cache included.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "tracking_fixture.hpp"
#include "nn/checkpoint.hpp"
#include "rl/heading.hpp"
#include "rl/reference_switch.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::rl {
namespace {

using Fixture = testing_assets::TrackingFixture;
using testing_assets::episode_steps;

humanoid::MotionFrameBatch sampled(const humanoid::MotionLibrary& library, int clip, double time) {
  humanoid::MotionFrameBatch frames;
  const int clips[1] = {clip};
  const double times[1] = {time};
  library.sample(clips, times, frames);
  return frames;
}

TEST(ReferenceSwitch, AnAnchorTurnsAndShiftsPositionsRotationsAndVelocities) {
  Fixture f;
  humanoid::MotionFrameBatch frames = sampled(*f.motions, 0, 0.5);
  const humanoid::MotionFrameBatch before = frames;
  const humanoid::HorizontalAnchor quarter{M_PI / 2, 0.0, 0.0, 1.0,
                                           -2.0};  // (x, y) -> (-y + 1, x - 2)
  humanoid::apply_anchor(quarter, frames, 0);
  for (int b = 0; b < 24; ++b) {
    const double x = before.at(before.body_position, 3 * b, 0),
                 y = before.at(before.body_position, 3 * b + 1, 0);
    EXPECT_NEAR(frames.at(frames.body_position, 3 * b, 0), -y + 1.0, 1e-12);
    EXPECT_NEAR(frames.at(frames.body_position, 3 * b + 1, 0), x - 2.0, 1e-12);
    EXPECT_EQ(frames.at(frames.body_position, 3 * b + 2, 0),
              before.at(before.body_position, 3 * b + 2, 0));
    const double vx = before.at(before.body_linear_velocity, 3 * b, 0),
                 vy = before.at(before.body_linear_velocity, 3 * b + 1, 0);
    EXPECT_NEAR(frames.at(frames.body_linear_velocity, 3 * b, 0), -vy, 1e-12);
    EXPECT_NEAR(frames.at(frames.body_linear_velocity, 3 * b + 1, 0), vx, 1e-12);
  }
  // the root's heading turns by the anchor's yaw; the hinge angles stay
  EXPECT_NEAR(std::remainder(RootHeading(frames, 0).yaw() - RootHeading(before, 0).yaw() - M_PI / 2,
                             2 * M_PI),
              0.0, 1e-9);
  EXPECT_EQ(frames.hinge_angle, before.hinge_angle);
  EXPECT_TRUE(humanoid::HorizontalAnchor{}.identity());
}

TEST(ReferenceSwitch, APlannedSwitchLandsOnTheClosestPoseUnderTheOldRoot) {
  Fixture f;
  const ClipMatcher matcher(*f.motions);
  humanoid::MotionFrameBatch at_switch = sampled(*f.motions, 0, 1.2);  // 07_01, mid-stride
  humanoid::apply_anchor({0.7, 0.0, 0.0, 3.0, 1.0}, at_switch, 0);  // wherever the episode had it
  const int target = 6;                                             // 16_27, a walk with a turn
  const double dt = 1.0 / 30.0;
  const ClipMatcher::Match match = matcher.closest(target, at_switch, 0, kSwitchTailSteps * dt);
  const ReferenceSegment next = plan_switch(*f.motions, {target, match.time}, 40, at_switch, 0);
  EXPECT_EQ(next.clip, target);
  EXPECT_EQ(next.start_step, 40);
  // brute force over the frames that leave 10 control steps of the clip
  const humanoid::MotionClip& clip = f.motions->clip(target);
  int best = 0;
  for (int frame = 0; frame < clip.frame_count; ++frame) {
    if (clip.duration() - frame / clip.fps < 10 * dt) break;
    if (matcher.distance(target, frame, at_switch, 0) <
        matcher.distance(target, best, at_switch, 0))
      best = frame;
  }
  EXPECT_DOUBLE_EQ(next.start_time, best / clip.fps);
  humanoid::MotionFrameBatch landed = sampled(*f.motions, target, next.start_time);
  humanoid::apply_anchor(next.anchor, landed, 0);
  EXPECT_NEAR(landed.at(landed.body_position, 0, 0), at_switch.at(at_switch.body_position, 0, 0),
              1e-9);
  EXPECT_NEAR(landed.at(landed.body_position, 1, 0), at_switch.at(at_switch.body_position, 1, 0),
              1e-9);
  EXPECT_NEAR(
      std::remainder(RootHeading(landed, 0).yaw() - RootHeading(at_switch, 0).yaw(), 2 * M_PI), 0.0,
      1e-9);
}

TEST(ReferenceSwitch, SwitchingEpisodesChangeClipInTheirWindowAndStayContinuous) {
  Fixture f;
  TrackingTaskConfig config;
  config.seed = 4;
  config.switches = {1.0, 5, 9, 10.0};  // any match: every episode switches
  config.held_out_clips = {2};
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const auto env = f.env_for(task, 16);
  env->reset(4);
  int switched = 0;
  for (int e = 0; e < 16; ++e) {
    const ReferenceSegment first = task->segment_at(e, 0), next = task->segment_at(e, 9);
    if (next.clip == first.clip && next.start_step == first.start_step)
      continue;  // not yet in the window?
    ++switched;
    EXPECT_GE(next.start_step, 5);
    EXPECT_LE(next.start_step, 9);
    EXPECT_NE(next.clip, first.clip);
    EXPECT_NE(next.clip, 2) << "a held-out clip is never switched to";
    // the old segment's reference at the switch and the new one's share root (x, y) and heading
    const int k = next.start_step;
    humanoid::MotionFrameBatch old_ref =
        sampled(*f.motions, first.clip, first.start_time + (k - first.start_step) / 30.0);
    humanoid::apply_anchor(first.anchor, old_ref, 0);
    humanoid::MotionFrameBatch new_ref = sampled(*f.motions, next.clip, next.start_time);
    humanoid::apply_anchor(next.anchor, new_ref, 0);
    EXPECT_NEAR(new_ref.at(new_ref.body_position, 0, 0), old_ref.at(old_ref.body_position, 0, 0),
                1e-9)
        << "env " << e;
    EXPECT_NEAR(new_ref.at(new_ref.body_position, 1, 0), old_ref.at(old_ref.body_position, 1, 0),
                1e-9)
        << "env " << e;
    EXPECT_NEAR(
        std::remainder(RootHeading(new_ref, 0).yaw() - RootHeading(old_ref, 0).yaw(), 2 * M_PI),
        0.0, 1e-9);
  }
  EXPECT_EQ(switched, 16);  // share 1: every episode schedules its first switch at once
  // share 0 schedules none
  TrackingTaskConfig none;
  auto still = std::make_shared<TrackingTask>(f.model, f.motions, none);
  const auto still_env = f.env_for(still, 4);
  still_env->reset(4);
  for (int e = 0; e < 4; ++e) EXPECT_EQ(still->segment_at(e, 200).start_step, 0);
}

// Only transitions within max_match_rms are taken: feasible_switches keeps exactly the clips whose
// closest frame (brute force) lies within it, and with a bound no clip meets the same clip goes on,
// its time continuous, and tries again a window later.
TEST(ReferenceSwitch, OnlyTransitionsWithinTheMatchBoundAreTaken) {
  Fixture f;
  const ClipMatcher matcher(*f.motions);
  const humanoid::MotionFrameBatch walk = sampled(*f.motions, 0, 1.2);
  std::vector<int> candidates;
  for (int c = 1; c < f.motions->clip_count(); ++c) candidates.push_back(c);
  const double tail = kSwitchTailSteps / 30.0;
  for (const double bound : {0.05, 0.1, 0.2}) {
    std::vector<int> expected;
    for (const int c : candidates) {
      const humanoid::MotionClip& clip = f.motions->clip(c);
      double best = 1e300;
      for (int frame = 0; frame < clip.frame_count; ++frame) {
        if (frame > 0 && clip.duration() - frame / clip.fps < tail) break;
        best = std::min(best, matcher.distance(c, frame, walk, 0));
      }
      if (std::sqrt(best / 24) <= bound) expected.push_back(c);
    }
    std::vector<int> feasible;
    for (const FeasibleSwitch& s : feasible_switches(matcher, candidates, walk, 0, tail, bound)) {
      feasible.push_back(s.clip);
      EXPECT_EQ(s.time, matcher.closest(s.clip, walk, 0, tail).time);
    }
    EXPECT_EQ(feasible, expected)
        << "bound " << bound;
  }
  EXPECT_FALSE(feasible_switches(matcher, candidates, walk, 0, tail, 0.2).empty());
  TrackingTaskConfig config;
  config.switches = {1.0, 5, 9, 1e-9};
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const auto env = f.env_for(task, 8);
  env->reset(3);
  for (int e = 0; e < 8; ++e) {
    const ReferenceSegment first = task->segment_at(e, 0), next = task->segment_at(e, 9);
    ASSERT_GE(next.start_step, 5);
    EXPECT_EQ(next.clip, first.clip);
    EXPECT_NEAR(task->time_of(e, next.start_step + 1),
                first.start_time + (next.start_step + 1 - first.start_step) / 30.0, 1e-12);
  }
}

// After every step, a fresh task loaded from a checkpoint of the env observes exactly what the
// env returned, and a fresh task with the episodes of before the step scores the same rewards:
// the segments, anchors and scheduled switches are all in the checkpoint and the reference cache
// never serves a stale segment.
TEST(ReferenceSwitch, ACheckpointedTaskComputesWhatTheRunningOneDoes) {
  Fixture f;
  TrackingTaskConfig config;
  config.seed = 6;
  config.switches = {0.75, 3, 6, 0.1};
  auto task = std::make_shared<TrackingTask>(f.model, f.motions, config);
  const auto owned_env = f.env_for(task, 12);
  HumanoidEnv& env = *owned_env;
  VecEnvStep last = env.reset(6);
  const int n = env.num_envs(), nu = env.action_dim();
  std::vector<float> actions(static_cast<size_t>(n) * nu),
      observations(static_cast<size_t>(n) * env.obs_dim()), rewards(n);
  std::vector<uint8_t> terminated(n), truncated(n);
  int switches = 0;
  for (int t = 0; t < 14; ++t) {
    nn::Checkpoint before, after;
    env.save(before, "env");
    std::vector<int> clips_before(n);
    for (int e = 0; e < n; ++e) clips_before[e] = task->clip_of(e);
    // the reference pose as PD targets keeps episodes going past their switches
    actions.assign(last.guide_actions.begin(), last.guide_actions.end());
    ASSERT_EQ(actions.size(), static_cast<size_t>(n) * nu);
    const VecEnvStep s = env.step(actions.data());
    last = s;
    env.save(after, "env");
    TrackingTaskConfig plain;  // the checkpoint brings the switches
    TrackingTask observer(f.model, f.motions, plain);
    observer.load(after, "env.task");
    EXPECT_EQ(observer.config().switches, config.switches);
    observer.observe(env.state(), episode_steps(after, n).data(), nullptr, observations.data());
    EXPECT_TRUE(std::equal(observations.begin(), observations.end(), s.observations.begin()))
        << "step " << t;
    TrackingTask scorer(f.model, f.motions, plain);
    scorer.load(before, "env.task");
    std::vector<int32_t> steps = episode_steps(before, n);
    for (int32_t& k : steps) k += 1;
    scorer.score(env.state(), steps.data(), rewards.data(), terminated.data(), truncated.data());
    for (int e = 0; e < n; ++e) {
      if (s.terminated[e] || s.truncated[e]) continue;
      EXPECT_EQ(rewards[e], s.rewards[e]) << "step " << t << " env " << e;
      switches += task->clip_of(e) != clips_before[e];
    }
  }
  EXPECT_GT(switches, 0);
}

}  // namespace
}  // namespace mpyr::rl
