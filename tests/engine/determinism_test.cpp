// Determinism of the stability scenario (SMPL humanoid, random PD targets, contacts on): the state
// after K steps is bit-identical across repeated runs, thread counts and batch sizes, in float and
// double; resetting or poisoning some lanes leaves every other lane bit-identical.
// The 10,000-step version of the same checks is determinism_long_test.cpp (label `long`).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

// K: long enough for every env to hit the floor, make and break contacts and diverge from its
// neighbours (hashes of different envs differ), short enough that the whole file runs in seconds.
constexpr int kSteps = 240;

const Model& humanoid() {
  static const Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  return model;
}

struct ThreadCount {
  int previous = omp_get_max_threads();
  explicit ThreadCount(int n) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(previous); }
};

// Called before each step with the step index, so that a test can reset or poison lanes.
template <class Real>
using StepHook = std::function<void(int step, Simulator<Real>& sim, BatchState<Real>& state)>;

template <class Real>
BatchState<Real> run_scenario(int envs, int steps, int threads,
                              const StepHook<Real>& hook = nullptr) {
  ThreadCount scope(threads);
  Simulator<Real> sim(humanoid(), StepConfig{});
  BatchState<Real> state = sim.make_state(envs);
  const PdScenario scenario;
  for (int s = 0; s < steps; ++s) {
    if (hook) hook(s, sim, state);
    update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
  }
  return state;
}

template <class Real>
const char* precision_name() {
  return sizeof(Real) == 8 ? "double" : "float";
}

// The runs below are meaningful only if the scenario moves every env, differently per env, and
// keeps them healthy.
template <class Real>
void expect_nontrivial(const BatchState<Real>& state, const Model& model) {
  BatchState<Real> rest(model, state.num_envs, 1);
  std::set<std::uint64_t> distinct;
  for (int e = 0; e < state.num_envs; ++e) {
    EXPECT_NE(env_state_hash(state, e), env_state_hash(rest, e)) << "env " << e << " did not move";
    distinct.insert(env_state_hash(state, e));
  }
  EXPECT_EQ(static_cast<int>(distinct.size()), state.num_envs) << "envs share a trajectory";
  EXPECT_EQ(state.flagged_count(), 0);
}

template <class Real>
void check_repeat_threads_and_batch() {
  const Model& model = humanoid();
  const BatchState<Real> first = run_scenario<Real>(64, kSteps, 2);
  const BatchState<Real> second = run_scenario<Real>(64, kSteps, 2);
  const BatchState<Real> one_thread = run_scenario<Real>(64, kSteps, 1);
  const BatchState<Real> batch16 = run_scenario<Real>(16, kSteps, 1);
  // 17 envs: env 16 shares its SIMD block with 15 padding lanes instead of envs 17..31.
  const BatchState<Real> batch17 = run_scenario<Real>(17, kSteps, 2);
  expect_nontrivial(first, model);

  const std::uint64_t hash = batch_state_hash(first);
  std::printf(
      "%s, %d steps: batch-64 hash %016llx (run 1, 2 threads), %016llx (run 2, 2 threads), %016llx "
      "(1 thread)\n",
      precision_name<Real>(), kSteps, static_cast<unsigned long long>(hash),
      static_cast<unsigned long long>(batch_state_hash(second)),
      static_cast<unsigned long long>(batch_state_hash(one_thread)));
  EXPECT_EQ(batch_state_hash(second), hash) << "two identical runs differ";
  EXPECT_EQ(batch_state_hash(one_thread), hash) << "1 thread differs from 2 threads";
  int batch_mismatches = 0;
  for (int e = 0; e < 64; ++e) {
    EXPECT_EQ(env_state_hash(one_thread, e), env_state_hash(first, e))
        << "env " << e << ": 1 vs 2 threads";
    if (e < 16 && env_state_hash(batch16, e) != env_state_hash(first, e)) ++batch_mismatches;
    if (e < 17 && env_state_hash(batch17, e) != env_state_hash(first, e)) ++batch_mismatches;
  }
  std::printf(
      "%s: envs of the 16- and 17-env batches differing from the same env in the 64-env batch: "
      "%d\n",
      precision_name<Real>(), batch_mismatches);
  EXPECT_EQ(batch_mismatches, 0);
  EXPECT_EQ(batch16.flagged_count() + batch17.flagged_count(), 0);
}

TEST(Determinism, RepeatedRunsThreadCountsAndBatchSizesAgreeFloat) {
  check_repeat_threads_and_batch<float>();
}
TEST(Determinism, RepeatedRunsThreadCountsAndBatchSizesAgreeDouble) {
  check_repeat_threads_and_batch<double>();
}

// Envs reset half-way replay their trajectory from the start (the scenario is a function of the
// env's own step counter); every other env, including those sharing a SIMD block with a reset
// one, is bit-identical to an unreset run.
template <class Real>
void check_reset_subset(int envs) {
  const std::vector<int> reset_envs = {0, 3, 17, envs - 1};
  const int reset_step = kSteps / 2;
  const BatchState<Real> plain = run_scenario<Real>(envs, kSteps, 2);
  const BatchState<Real> with_reset = run_scenario<Real>(
      envs, kSteps, 2, [&](int step, Simulator<Real>& sim, BatchState<Real>& state) {
        if (step == reset_step) sim.reset(state, reset_envs);
      });
  const BatchState<Real> short_run = run_scenario<Real>(envs, kSteps - reset_step, 2);
  const std::set<int> reset_set(reset_envs.begin(), reset_envs.end());
  int others_differing = 0, replays_differing = 0;
  for (int e = 0; e < envs; ++e) {
    if (reset_set.count(e)) {
      EXPECT_NE(env_state_hash(with_reset, e), env_state_hash(plain, e))
          << "reset of env " << e << " had no effect";
      EXPECT_EQ(with_reset.steps[e], static_cast<std::uint64_t>(kSteps - reset_step));
      if (env_state_hash(with_reset, e) != env_state_hash(short_run, e)) ++replays_differing;
    } else if (env_state_hash(with_reset, e) != env_state_hash(plain, e)) {
      ++others_differing;
    }
  }
  std::printf(
      "%s, %d envs, reset of %zu envs at step %d: untouched envs differing %d, reset envs not "
      "replaying %d\n",
      precision_name<Real>(), envs, reset_envs.size(), reset_step, others_differing,
      replays_differing);
  EXPECT_EQ(others_differing, 0);
  EXPECT_EQ(replays_differing, 0);
  EXPECT_EQ(with_reset.flagged_count(), 0);
}

TEST(Determinism, ResetOfSomeLanesLeavesOthersBitIdenticalFloat) { check_reset_subset<float>(48); }
TEST(Determinism, ResetOfSomeLanesLeavesOthersBitIdenticalDouble) {
  check_reset_subset<double>(24);
}

// A lane poisoned mid-run (NaN velocity in one, infinite position in another) is flagged and
// frozen; every other lane, including its SIMD block peers, is bit-identical to a clean run. Once
// reset, the poisoned lane runs again and replays from the start.
template <class Real>
void check_poisoned_lanes(int envs) {
  const int nan_env = 5, inf_env = 18;
  const int poison_step = kSteps / 3, reset_step = 2 * kSteps / 3;
  const BatchState<Real> clean = run_scenario<Real>(envs, kSteps, 2);
  std::uint64_t frozen_hash_nan = 0, steps_when_frozen = 0;
  int flagged_after_poison = -1;
  const BatchState<Real> poisoned = run_scenario<Real>(
      envs, reset_step, 2, [&](int step, Simulator<Real>&, BatchState<Real>& state) {
        if (step == poison_step) {
          state.v(6, nan_env) = std::numeric_limits<Real>::quiet_NaN();  // a hip hinge velocity
          state.q(2, inf_env) = std::numeric_limits<Real>::infinity();   // pelvis height
        }
        if (step == poison_step + 1) {
          flagged_after_poison = state.flagged_count();
          frozen_hash_nan = env_state_hash(state, nan_env);
          steps_when_frozen = state.steps[nan_env];
        }
      });
  EXPECT_EQ(flagged_after_poison, 2);
  EXPECT_EQ(poisoned.flagged[nan_env], 1);
  EXPECT_EQ(poisoned.flagged[inf_env], 1);
  // Frozen: a flagged lane keeps the state it had when it was flagged and stops counting steps.
  EXPECT_EQ(env_state_hash(poisoned, nan_env), frozen_hash_nan);
  EXPECT_EQ(poisoned.steps[nan_env], steps_when_frozen);
  EXPECT_TRUE(std::isnan(poisoned.v(6, nan_env)));

  // Continue the same run: reset the poisoned lanes and step to kSteps.
  BatchState<Real> resumed = poisoned;
  {
    ThreadCount scope(2);
    Simulator<Real> sim(humanoid(), StepConfig{});
    sim.reset(resumed, {nan_env, inf_env});
    EXPECT_EQ(resumed.flagged_count(), 0);
    const PdScenario scenario;
    for (int s = reset_step; s < kSteps; ++s) {
      update_pd_targets(sim.model(), scenario, resumed);
      sim.step(resumed);
    }
  }
  const BatchState<Real> replay = run_scenario<Real>(envs, kSteps - reset_step, 2);
  int others_differing = 0;
  for (int e = 0; e < envs; ++e) {
    if (e == nan_env || e == inf_env) {
      EXPECT_EQ(resumed.flagged[e], 0) << "env " << e;
      EXPECT_EQ(env_state_hash(resumed, e), env_state_hash(replay, e))
          << "env " << e << " after reset";
    } else {
      if (env_state_hash(resumed, e) != env_state_hash(clean, e)) ++others_differing;
      EXPECT_EQ(resumed.flagged[e], 0) << "env " << e;
    }
  }
  std::printf(
      "%s, %d envs, 2 poisoned lanes: flagged after poisoning %d, other envs differing from a "
      "clean run %d\n",
      precision_name<Real>(), envs, flagged_after_poison, others_differing);
  EXPECT_EQ(others_differing, 0);
}

TEST(Determinism, NonFiniteLaneIsFlaggedOthersStayBitIdenticalFloat) {
  check_poisoned_lanes<float>(32);
}
TEST(Determinism, NonFiniteLaneIsFlaggedOthersStayBitIdenticalDouble) {
  check_poisoned_lanes<double>(24);
}

}  // namespace
}  // namespace mpyr::engine
