// Adaptive substeps: a lane whose fastest rotational dof would turn more than substep_angle in
// one step takes that step as `substeps` steps of timestep / substeps. The test's references are
// the engine run at the finer timestep with substeps off, and the same batch without the fast
// lane: the fast lane must equal the first bit for bit, and every other lane of its block the
// second, so a lane's trajectory still depends on nothing but its own state.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <string>
#include <vector>

#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

Model humanoid() { return load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"); }

constexpr int kFastEnv = 3;

// Envs at the rest pose, each with small distinct PD targets; env kFastEnv's left elbow spins
// at `elbow_rate` rad/s about its z hinge.
template <class Real>
BatchState<Real> batch(const Simulator<Real>& sim, int envs, double elbow_rate) {
  BatchState<Real> state = sim.make_state(envs);
  const Model& model = sim.model();
  for (int e = 0; e < envs; ++e) {
    for (int u = 0; u < model.nu(); ++u) {
      state.target[static_cast<size_t>(u) * state.stride + e] = static_cast<Real>(0.02 * ((u + e) % 7 - 3));
    }
  }
  const int elbow = model.joint_dof_adr[model.find_joint("L_Elbow_z")];
  state.v(elbow, kFastEnv) = static_cast<Real>(elbow_rate);
  return state;
}

template <class Real>
void expect_env_equal(const Model& model, const BatchState<Real>& a, int env_a, const BatchState<Real>& b,
                      int env_b, const char* what) {
  int differing = 0;
  for (int i = 0; i < model.nq; ++i) differing += a.qpos[i * a.stride + env_a] != b.qpos[i * b.stride + env_b];
  for (int i = 0; i < model.nv; ++i) differing += a.qvel[i * a.stride + env_a] != b.qvel[i * b.stride + env_b];
  EXPECT_EQ(differing, 0) << what << ": env " << env_a << " vs env " << env_b;
}

template <class Real>
void fast_lane_equals_the_finer_step() {
  omp_set_num_threads(1);
  const Model model = humanoid();
  StepConfig config;  // dt 1/120, 8 substeps past 0.75 rad per step
  ASSERT_GT(config.substeps, 1);
  const double rate = 2.0 * config.substep_angle / config.timestep;  // 2 rad per step: substeps
  Simulator<Real> sim(model, config);
  StepConfig finer = config;
  finer.timestep = config.timestep / config.substeps;
  finer.substeps = 1;
  Simulator<Real> reference(model, finer);

  const int envs = std::max(2 * Simulator<Real>::kLaneWidth, 8);
  auto state = batch(sim, envs, rate);
  auto expected = batch(reference, envs, rate);
  sim.step(state);
  for (int s = 0; s < config.substeps; ++s) reference.step(expected);
  ASSERT_EQ(state.flagged[kFastEnv], 0);
  expect_env_equal(model, state, kFastEnv, expected, kFastEnv, "the fast lane after one step");
  EXPECT_EQ(state.steps[kFastEnv], 1);
  // A lane below the angle did not substep: it differs from the finer step's result.
  int differing = 0;
  for (int i = 0; i < model.nv; ++i) differing += state.v(i, 0) != expected.v(i, 0);
  EXPECT_GT(differing, 0);
}

TEST(AdaptiveSubsteps, FastLaneEqualsTheFinerStepFloat) { fast_lane_equals_the_finer_step<float>(); }
TEST(AdaptiveSubsteps, FastLaneEqualsTheFinerStepDouble) { fast_lane_equals_the_finer_step<double>(); }

// 60 steps (contacts, warm starts and the merged contact record included): every env but the
// fast one is bit-identical to the same batch in which nothing spins, at 1 and 2 threads.
template <class Real>
void peers_keep_their_single_step() {
  const Model model = humanoid();
  StepConfig config;
  const double rate = 2.0 * config.substep_angle / config.timestep;  // within the speed bound
  Simulator<Real> sim(model, config);
  const int envs = std::max(2 * Simulator<Real>::kLaneWidth, 8);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    auto spinning = batch(sim, envs, rate);
    auto calm = batch(sim, envs, 0.0);
    for (int s = 0; s < 60; ++s) {
      sim.step(spinning);
      sim.step(calm);
    }
    for (int e = 0; e < envs; ++e) {
      if (e == kFastEnv) continue;
      EXPECT_EQ(spinning.flagged[e], 0);
      expect_env_equal(model, spinning, e, calm, e, "a peer of the fast lane");
    }
    EXPECT_EQ(spinning.flagged[kFastEnv], 0);
  }
}

TEST(AdaptiveSubsteps, PeersKeepTheirSingleStepFloat) { peers_keep_their_single_step<float>(); }
TEST(AdaptiveSubsteps, PeersKeepTheirSingleStepDouble) { peers_keep_their_single_step<double>(); }

// The fast lane itself does not depend on its peers either: the same lane among calm peers and
// among peers that spin (and so substep, or not, at other steps) and carry other targets.
template <class Real>
void fast_lane_does_not_depend_on_its_peers() {
  omp_set_num_threads(1);
  const Model model = humanoid();
  StepConfig config;
  const double rate = 2.0 * config.substep_angle / config.timestep;
  Simulator<Real> sim(model, config);
  const int envs = std::max(2 * Simulator<Real>::kLaneWidth, 8);
  auto alone = batch(sim, envs, rate);
  auto crowded = batch(sim, envs, rate);
  for (int e = 0; e < envs; ++e) {
    if (e == kFastEnv) continue;
    for (int u = 0; u < model.nu(); ++u) crowded.u(u, e) = static_cast<Real>(0.3 * ((u * 3 + e) % 5 - 2));
    crowded.v(6 + e % (model.nv - 6), e) = static_cast<Real>(rate * (e % 3) / 2.0);
  }
  for (int s = 0; s < 60; ++s) {
    sim.step(alone);
    sim.step(crowded);
  }
  long substepped = 0;
  for (int e = 0; e < envs; ++e) substepped += e == kFastEnv ? 0 : crowded.substepped[e];
  EXPECT_GT(substepped, 0);  // some peers substepped too
  EXPECT_GT(alone.substepped[kFastEnv], 0);
  expect_env_equal(model, alone, kFastEnv, crowded, kFastEnv, "the fast lane among other peers");
}

TEST(AdaptiveSubsteps, FastLaneDoesNotDependOnItsPeersFloat) { fast_lane_does_not_depend_on_its_peers<float>(); }

// A block's step does not depend on what the thread's workspace stepped before: the second
// block of a batch whose first block substeps equals the same envs stepped as a batch of their own.
TEST(AdaptiveSubsteps, NextBlockDoesNotDependOnTheWorkspaceHistory) {
  omp_set_num_threads(1);
  const Model model = humanoid();
  StepConfig config;
  const double rate = 2.0 * config.substep_angle / config.timestep;
  Simulator<float> sim(model, config);
  const int width = Simulator<float>::kLaneWidth;
  auto both = batch(sim, 2 * width, rate);  // block 0 holds the fast lane
  auto second = sim.make_state(width);
  for (int e = 0; e < width; ++e) {
    for (int u = 0; u < model.nu(); ++u) second.u(u, e) = both.u(u, width + e);
  }
  for (int s = 0; s < 60; ++s) {
    sim.step(both);
    sim.step(second);
  }
  EXPECT_GT(both.substepped[kFastEnv], 0);
  for (int e = 0; e < width; ++e) expect_env_equal(model, both, width + e, second, e, "the second block");
}

// The stability scenario (random PD targets) over 24 envs and over 48: the first 24 are
// bit-identical whatever shares their blocks (padding lanes included), with substeps taken. At the
// default angle (0.75 rad) whether any of these 24 envs substeps in 10 s is a matter of rounding
// (12 to 17 per 10^6 env-steps); 0.3 rad makes substeps routine, so the test always exercises them.
TEST(AdaptiveSubsteps, ScenarioDoesNotDependOnTheBatchSize) {
  omp_set_num_threads(1);
  const Model model = humanoid();
  StepConfig config;
  config.substep_angle = 0.3;
  Simulator<float> sim(model, config);
  PdScenario scenario;
  auto small = sim.make_state(24);
  auto large = sim.make_state(48);
  for (int s = 0; s < 1200; ++s) {
    update_pd_targets(sim.model(), scenario, small);
    update_pd_targets(sim.model(), scenario, large);
    sim.step(small);
    sim.step(large);
  }
  long substepped = 0;
  for (int e = 0; e < 24; ++e) substepped += small.substepped[e];
  EXPECT_GT(substepped, 0);
  for (int e = 0; e < 24; ++e) expect_env_equal(model, small, e, large, e, "24 vs 48 envs");
}

// Where no lane reaches the angle the engine takes exactly the steps it took without substeps.
TEST(AdaptiveSubsteps, CalmBatchIsUnchanged) {
  omp_set_num_threads(1);
  const Model model = humanoid();
  StepConfig off;
  off.substeps = 1;
  Simulator<float> adaptive(model, StepConfig{}), single(model, off);
  const int envs = std::max(2 * Simulator<float>::kLaneWidth, 8);
  auto a = batch(adaptive, envs, 0.0);
  auto b = batch(single, envs, 0.0);
  for (int s = 0; s < 60; ++s) {
    adaptive.step(a);
    single.step(b);
  }
  EXPECT_EQ(batch_state_hash(a), batch_state_hash(b));
}

}  // namespace
}  // namespace mpyr::engine
