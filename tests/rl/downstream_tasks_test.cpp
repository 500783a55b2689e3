// The downstream tasks (speed, reach; rl/downstream_task.hpp) on the bundled humanoid and clips:
// rewards and goal observations against hand-computed cases, goal schedules, draws that do not
// depend on the batch, the fall termination from the engine's contact forces, and save/load.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <vector>

#include "bundled_assets.hpp"
#include "engine/step.hpp"
#include "humanoid/tracking.hpp"
#include "nn/checkpoint.hpp"
#include "rl/reach_task.hpp"
#include "rl/speed_task.hpp"
#include "task_bench.hpp"

namespace mpyr::rl {
namespace {

const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

constexpr int kProprio = humanoid::kProprioceptionSize;

using testing_assets::seeded;

// The task on the bundled humanoid and clips.
template <class Task>
struct Bench : testing_assets::TaskBench<Task> {
  explicit Bench(int envs, uint64_t seed = 7, int64_t episode = 0)
      : testing_assets::TaskBench<Task>(
            testing_assets::bundled_humanoid(), envs,
            [seed](const engine::Model& model, const engine::StepConfig& physics) {
              return std::make_shared<Task>(model, physics, testing_assets::bundled_motions(model),
                                            seeded(seed));
            },
            episode) {}
};

TEST(SpeedTask, RewardAgainstHandComputedCases) {
  Bench<SpeedTask> b(1);
  EXPECT_DOUBLE_EQ(b.task->speed_reward(3.0, 0.0, 0.0, 3.0), 1.0);
  // along 2 (error 1), across 1: exp(-0.25 (1 + 0.1))
  EXPECT_NEAR(b.task->speed_reward(2.0, 1.0, 0.0, 3.0), std::exp(-0.275), 1e-12);
  // heading north (theta = pi/2) while moving east at 1 m/s: along 0, across 1
  EXPECT_NEAR(b.task->speed_reward(1.0, 0.0, M_PI / 2, 2.0), std::exp(-0.25 * (4.0 + 0.1)), 1e-12);
}

TEST(SpeedTask, RootMovingAtTheTargetVelocityScoresOne) {
  Bench<SpeedTask> b(4);
  for (int e = 0; e < 4; ++e) {
    const double theta = 0.4 + e, speed = 0.5 + e;
    b.task->set_goal(e, std::vector<float>{static_cast<float>(theta), static_cast<float>(speed)});
    b.set_root_yaw(e, 1.3 * e);  // the heading does not matter, only the root velocity
    b.state.v(0, e) = static_cast<float>(speed * std::cos(static_cast<float>(theta)));
    b.state.v(1, e) = static_cast<float>(speed * std::sin(static_cast<float>(theta)));
  }
  b.steps.assign(4, 1);
  b.score();
  for (int e = 0; e < 4; ++e) EXPECT_NEAR(b.rewards[e], 1.0f, 1e-5f) << "env " << e;
  // the opposite velocity: along -speed, error (2 speed)^2
  for (int e = 0; e < 4; ++e) {
    b.state.v(0, e) = -b.state.v(0, e);
    b.state.v(1, e) = -b.state.v(1, e);
  }
  b.score();
  for (int e = 0; e < 4; ++e) {
    const double speed = 0.5 + e;
    EXPECT_NEAR(b.rewards[e], std::exp(-0.25 * 4 * speed * speed), 1e-5) << "env " << e;
  }
}

TEST(SpeedTask, ObservesTheTargetDirectionInTheHeadingFrame) {
  Bench<SpeedTask> b(2);
  b.set_root_yaw(0, 0.5);
  b.set_root_yaw(1, -2.0);
  b.task->set_goal(0, std::vector<float>{1.5f, 2.0f});
  b.task->set_goal(1, std::vector<float>{0.0f, 4.5f});
  b.observe();
  EXPECT_NEAR(b.goal_observation(0)[0], std::cos(1.0), 1e-5);
  EXPECT_NEAR(b.goal_observation(0)[1], std::sin(1.0), 1e-5);
  EXPECT_FLOAT_EQ(b.goal_observation(0)[2], 2.0f);
  EXPECT_NEAR(b.goal_observation(1)[0], std::cos(2.0), 1e-5);
  EXPECT_NEAR(b.goal_observation(1)[1], std::sin(2.0), 1e-5);
  EXPECT_FLOAT_EQ(b.goal_observation(1)[2], 4.5f);
  EXPECT_EQ(b.task->obs_dim(), kProprio + 3);
  // the proprioception comes first: its first entry is the root height
  EXPECT_NEAR(b.observations[0], b.state.q(2, 0), 1e-5);
}

TEST(SpeedTask, GoalsChangeOnlyAtTheirScheduledStepsEvery100To200Steps) {
  Bench<SpeedTask> b(16);
  std::vector<std::vector<float>> last(16);
  std::vector<int> last_change(16, 0), shortest(16, 1 << 30), longest(16, 0), changes(16, 0);
  for (int e = 0; e < 16; ++e) last[e].assign(b.task->goal(e).begin(), b.task->goal(e).end());
  for (int t = 1; t <= 1000; ++t) {
    b.steps.assign(16, t);
    std::vector<int32_t> due(16);
    for (int e = 0; e < 16; ++e) due[e] = b.task->next_draw_step(e);
    b.score();
    for (int e = 0; e < 16; ++e) {
      const std::vector<float> now(b.task->goal(e).begin(), b.task->goal(e).end());
      const bool changed = now != last[e];
      EXPECT_EQ(changed, t == due[e]) << "env " << e << " step " << t;
      if (!changed) continue;
      const int held = t - last_change[e];
      shortest[e] = std::min(shortest[e], held);
      longest[e] = std::max(longest[e], held);
      changes[e] += 1;
      last_change[e] = t;
      last[e] = now;
      EXPECT_GE(now[0], 0.0f);
      EXPECT_LT(now[0], 2 * M_PI);
      EXPECT_GE(now[1], 0.0f);
      EXPECT_LE(now[1], 5.0f);
    }
  }
  int overall_short = 1 << 30, overall_long = 0;
  for (int e = 0; e < 16; ++e) {
    EXPECT_GE(changes[e], 4);  // 1000 steps of holds of at most 200
    overall_short = std::min(overall_short, shortest[e]);
    overall_long = std::max(overall_long, longest[e]);
  }
  EXPECT_GE(overall_short, 100);
  EXPECT_LE(overall_long, 200);
  EXPECT_LT(overall_short, 130);  // the holds spread over the range
  EXPECT_GT(overall_long, 170);
}

TEST(SpeedTask, GoalDrawsDoNotDependOnTheBatch) {
  Bench<SpeedTask> small(3, 11), large(8, 11), other_seed(3, 12);
  for (int e = 0; e < 3; ++e) {
    const std::vector<float> a(small.task->goal(e).begin(), small.task->goal(e).end());
    const std::vector<float> b(large.task->goal(e).begin(), large.task->goal(e).end());
    const std::vector<float> c(other_seed.task->goal(e).begin(), other_seed.task->goal(e).end());
    EXPECT_EQ(a, b) << "env " << e;
    EXPECT_NE(a, c) << "env " << e;
    EXPECT_EQ(small.task->next_draw_step(e), large.task->next_draw_step(e));
  }
}

TEST(ReachTask, HandOnTheTargetScoresOneAndTheRewardFollowsTheDistance) {
  Bench<ReachTask> b(3);
  b.steps.assign(3, 1);
  b.score();  // reads the humanoid
  const humanoid::MotionFrameBatch& h = b.task->humanoid();
  const int hand = b.task->hand_body();
  for (int e = 0; e < 3; ++e) {
    std::vector<float> target(3);
    for (int a = 0; a < 3; ++a)
      target[a] = static_cast<float>(h.at(h.body_position, 3 * hand + a, e));
    target[2] += 0.1f * static_cast<float>(e);  // env 0 on the hand, 1 and 2 above it
    b.task->set_goal(e, target);
  }
  b.score();
  EXPECT_NEAR(b.rewards[0], 1.0f, 1e-6f);
  EXPECT_NEAR(b.rewards[1], std::exp(-4.0 * 0.01), 1e-5);
  EXPECT_NEAR(b.rewards[2], std::exp(-4.0 * 0.04), 1e-5);
}

TEST(ReachTask, ObservesTheTargetInTheHeadingFrameAndDrawsAroundTheRoot) {
  Bench<ReachTask> b(8);
  b.observe();
  const humanoid::MotionFrameBatch& h = b.task->humanoid();
  for (int e = 0; e < 8; ++e) {  // the draws at the episode start
    const auto goal = b.task->goal(e);
    EXPECT_LE(std::fabs(goal[0] - h.at(h.body_position, 0, e)), 1.0 + 1e-5);
    EXPECT_LE(std::fabs(goal[1] - h.at(h.body_position, 1, e)), 1.0 + 1e-5);
    EXPECT_GE(goal[2], 0.2f);
    EXPECT_LE(goal[2], 2.0f);
  }
  b.set_root_yaw(0, M_PI / 2);  // facing +y: world +x is the root's -y
  b.observe();
  const float rx = b.state.q(0, 0), ry = b.state.q(1, 0), rz = b.state.q(2, 0);
  b.task->set_goal(0, std::vector<float>{rx + 0.5f, ry + 0.25f, 1.0f});
  b.observe();
  EXPECT_NEAR(b.goal_observation(0)[0], 0.25, 1e-5);
  EXPECT_NEAR(b.goal_observation(0)[1], -0.5, 1e-5);
  EXPECT_NEAR(b.goal_observation(0)[2], 1.0 - rz, 1e-5);
}

TEST(DownstreamTask, LyingOnTheGroundIsAFallStandingIsNot) {
  Bench<SpeedTask> b(2);
  // env 1 is dropped on its back (pitched 90 degrees about y, the pelvis 0.12 m above the floor)
  // and lies there after a second; env 0 stands on its reference start (PD at the start pose)
  b.state.q(0, 1) = 0.0f;
  b.state.q(1, 1) = 0.0f;
  b.state.q(2, 1) = 0.12f;
  b.state.q(3, 1) = static_cast<float>(std::cos(-M_PI / 4));
  b.state.q(4, 1) = 0.0f;
  b.state.q(5, 1) = static_cast<float>(std::sin(-M_PI / 4));
  b.state.q(6, 1) = 0.0f;
  for (int i = 0; i < b.model.nv; ++i) b.state.v(i, 1) = 0.0f;
  b.sim.step(b.state, 120);  // 1 s: settled on the floor
  b.steps.assign(2, 2);
  b.score();
  EXPECT_EQ(b.terminated[0], 0);  // the reference start stands
  EXPECT_EQ(b.terminated[1], 1);
  b.steps.assign(2, 1);  // ... but never on the first step
  b.score();
  EXPECT_EQ(b.terminated[1], 0);
}

TEST(DownstreamTask, SaveAndLoadContinueTheSameGoals) {
  Bench<ReachTask> a(4), b(4, 7, 5);  // b: other episodes, so other goals until it loads a's
  for (int t = 1; t <= 120; ++t) {
    a.steps.assign(4, t);
    a.score();
  }
  nn::Checkpoint checkpoint;
  a.task->save(checkpoint, "task");
  b.task->load(checkpoint, "task");
  b.state = a.state;
  for (int t = 121; t <= 400; ++t) {
    a.steps.assign(4, t);
    b.steps.assign(4, t);
    a.score();
    b.score();
    ASSERT_EQ(a.rewards, b.rewards) << "step " << t;
    for (int e = 0; e < 4; ++e) {
      const std::vector<float> ga(a.task->goal(e).begin(), a.task->goal(e).end());
      const std::vector<float> gb(b.task->goal(e).begin(), b.task->goal(e).end());
      ASSERT_EQ(ga, gb) << "env " << e << " step " << t;
    }
  }
}

}  // namespace
}  // namespace mpyr::rl
