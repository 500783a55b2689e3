// The strike task (rl/strike_task.hpp) in the composed scene (humanoid + assets/strike_target.xml):
// the target at rest on the floor carries its weight (the engine's contact forces), placements
// follow the near/far split, rewards against hand-computed cases, a target knocked over by the
// physics scores 1, and a push by a non-strike body ends the episode while one by a strike body
// does not.
#include "rl/strike_task.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bundled_assets.hpp"
#include "engine/contact_report.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/model_compose.hpp"
#include "engine/step.hpp"
#include "humanoid/smpl_skeleton.hpp"
#include "task_bench.hpp"

namespace mpyr::rl {
namespace {

const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

engine::Model strike_scene() {
  const std::string assets = std::string(MPYR_SOURCE_DIR) + "/assets/";
  return engine::load_scene(assets + "smpl_humanoid.xml", {assets + "strike_target.xml"});
}

// The task in the composed scene; steps start at 2, past the first step that no fall counts in.
struct Bench : testing_assets::TaskBench<StrikeTask> {
  explicit Bench(int envs, StrikeTaskConfig config = {})
      : testing_assets::TaskBench<StrikeTask>(
            strike_scene(), envs,
            [config](const engine::Model& model, const engine::StepConfig& physics) {
              return std::make_shared<StrikeTask>(model, physics,
                                                  testing_assets::bundled_motions(model),
                                                  testing_assets::seeded(5), config);
            }) {
    steps.assign(static_cast<size_t>(envs), 2);
  }
  // Env e's target at (x, y) relative to its root, yaw 0, tilted by `tilt` about x, at rest.
  void put_target(int e, double x, double y, double z, double tilt = 0.0) {
    const int q = task->target_qpos();
    state.q(q, e) = state.q(0, e) + static_cast<float>(x);
    state.q(q + 1, e) = state.q(1, e) + static_cast<float>(y);
    state.q(q + 2, e) = static_cast<float>(z);
    state.q(q + 3, e) = static_cast<float>(std::cos(tilt / 2));
    state.q(q + 4, e) = static_cast<float>(std::sin(tilt / 2));
    state.q(q + 5, e) = 0.0f;
    state.q(q + 6, e) = 0.0f;
    for (int k = 0; k < 6; ++k) state.v(task->target_dof() + k, e) = 0.0f;
  }
};

TEST(StrikeTask, TheSceneAppendsTheTargetAfterTheHumanoid) {
  const engine::Model scene = strike_scene();
  const engine::Model humanoid = testing_assets::bundled_humanoid();
  EXPECT_EQ(scene.nq, humanoid.nq + 7);
  EXPECT_EQ(scene.nu(), humanoid.nu());
  EXPECT_EQ(scene.find_body("target"), humanoid.nbody());
  EXPECT_NEAR(scene.body_mass[static_cast<size_t>(humanoid.nbody())], 0.4 * 0.4 * 1.8 * 30, 1e-9);
}

TEST(StrikeTask, TheTargetAtRestOnTheFloorCarriesItsWeight) {
  Bench b(2);
  for (int e = 0; e < 2; ++e) b.put_target(e, 4.0, 0.0, 0.9);  // far from the humanoid
  b.sim.step(b.state, 240);
  const int target = b.model.find_body("target");
  std::vector<double> floor(2);
  engine::pair_contact_forces(b.model, b.sim.collision_plan(), b.state, 0, target, floor);
  const double weight = b.model.body_mass[static_cast<size_t>(target)] * 9.81;
  for (int e = 0; e < 2; ++e) EXPECT_NEAR(floor[e], weight, 1e-3 * weight) << "env " << e;
  EXPECT_NEAR(b.task->target_up_z(b.state, 0), 1.0, 1e-6);
}

TEST(StrikeTask, ATargetOnTheFloorIsNoFallOfTheHumanoid) {
  // the fall rule looks at the humanoid's bodies only: the target touching the floor is not a
  // low non-foot body in contact
  Bench b(4);
  for (int e = 0; e < 4; ++e) b.put_target(e, 3.0 + e, 0.0, 0.9);
  b.sim.step(b.state, 4);
  b.score();
  for (int e = 0; e < 4; ++e) EXPECT_EQ(b.terminated[e], 0) << "env " << e;
}

TEST(StrikeTask, PlacementsSplitNearAndFarAroundTheRootUpright) {
  Bench b(400);
  int near = 0;
  for (int e = 0; e < 400; ++e) {
    const int q = b.task->target_qpos();
    const double d =
        std::hypot(b.state.q(q, e) - b.state.q(0, e), b.state.q(q + 1, e) - b.state.q(1, e));
    EXPECT_GE(d, 0.5 - 1e-4);
    EXPECT_LE(d, 10.0 + 1e-4);
    near += d <= 1.5;
    EXPECT_NEAR(b.task->target_up_z(b.state, e), 1.0, 1e-6);
    EXPECT_FLOAT_EQ(b.state.q(q + 2, e), 0.9f);
  }
  EXPECT_GT(near, 160);  // about half of 400
  EXPECT_LT(near, 240);
}

TEST(StrikeTask, RewardAgainstHandComputedCases) {
  Bench b(3);
  b.score();  // the humanoid's state
  for (int e = 0; e < 3; ++e)
    for (int i = 0; i < 6; ++i) b.state.v(i, e) = 0.0f;
  b.put_target(0, 3.0, 0.0, 0.9);  // standing, the root still: 0.6 * 0 + 0.4 * 0
  b.put_target(1, 0.0, 3.0, 0.9);  // standing, the root moving toward it at 1 m/s: 0.4
  b.state.v(1, 1) = 1.0f;
  b.put_target(2, 3.0, 0.0, 0.9, M_PI / 3);  // tilted 60 degrees, root at 0.5 m/s toward it
  b.state.v(0, 2) = 0.5f;
  b.score();
  EXPECT_NEAR(b.rewards[0], 0.0f, 1e-6f);
  EXPECT_NEAR(b.rewards[1], 0.4f, 1e-5f);
  EXPECT_NEAR(b.rewards[2], 0.6 * (1 - std::cos(M_PI / 3)) + 0.4 * std::exp(-4 * 0.25), 1e-5);
  b.put_target(2, 3.0, 0.0, 0.2, M_PI / 2);  // lying: 1
  b.score();
  EXPECT_FLOAT_EQ(b.rewards[2], 1.0f);
}

TEST(StrikeTask, ATargetToppledByThePhysicsScoresOne) {
  Bench b(1);
  b.put_target(0, 5.0, 0.0, 0.9);
  b.state.v(b.task->target_dof() + 3, 0) = 3.0f;  // spun about its x axis: it falls over
  b.sim.step(b.state, 360);
  b.score();
  EXPECT_LT(b.task->target_up_z(b.state, 0), 0.2);
  EXPECT_FLOAT_EQ(b.rewards[0], 1.0f);
}

TEST(StrikeTask, APushByANonStrikeBodyEndsTheEpisodeAStrikeBodysDoesNot) {
  // the same push (the target thrown at the pelvis at 3 m/s) scored by the default task, whose
  // strike bodies are the right hand, wrist and elbow, and by one that counts every body as a
  // strike body
  StrikeTaskConfig everything;
  everything.strike_bodies.assign(humanoid::kSmplJointNames.begin(),
                                  humanoid::kSmplJointNames.end());
  for (const bool exempt : {false, true}) {
    Bench b(1, exempt ? everything : StrikeTaskConfig{});
    b.sim.step(b.state, 1);
    b.score();
    const humanoid::MotionFrameBatch& h = b.task->humanoid();
    b.put_target(0, h.at(h.body_position, 0, 0) - b.state.q(0, 0) + 0.28, 0.0, 0.9);
    b.state.v(b.task->target_dof(), 0) = -3.0f;  // thrown at the pelvis
    // the hardest push on the target by a body other than the strike ones, physics step by step
    // until it lands (the gap to close depends on the start pose the motion set gave)
    double strongest = 0.0;
    for (int step = 0; step < 16 && strongest <= 50.0; ++step) {
      b.sim.step(b.state, 1);
      for (int j = 0; j < humanoid::kSmplJointCount; ++j) {
        const std::string name = humanoid::kSmplJointNames[static_cast<size_t>(j)];
        if (name == "R_Hand" || name == "R_Wrist" || name == "R_Elbow") continue;
        std::vector<double> force(1);
        engine::pair_contact_forces(b.model, b.sim.collision_plan(), b.state,
                                    b.model.find_body("target"), b.model.find_body(name), force);
        strongest = std::max(strongest, force[0]);
      }
    }
    ASSERT_GT(strongest, 50.0);
    b.score();
    EXPECT_EQ(b.terminated[0], exempt ? 0 : 1) << (exempt ? "every body a strike body" : "default");
  }
}

// The target resting beside a standing humanoid drops no contact candidate: the humanoid's feet
// alone take 16 slots, and the slots grow with the scene's contacts.
TEST(StrikeTask, TheSceneKeepsTheTargetsContactsBesideTheFeet) {
  Bench b(1);
  b.put_target(0, 0.28, 0.0, 0.9);
  b.state.v(b.task->target_dof(), 0) = -3.0f;  // thrown at the pelvis, as the push test does
  int most = 0;
  for (int step = 0; step < 16; ++step) {
    b.sim.step(b.state, 1);
    most = std::max(most, static_cast<int>(b.state.contact_count[0]));
    EXPECT_EQ(b.state.contact_overflow[0], 0) << "step " << step;
  }
  EXPECT_GT(most, 16);  // more than the humanoid's own 16 slots would have held
}

}  // namespace
}  // namespace mpyr::rl
