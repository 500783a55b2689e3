// The determinism spec of the engine issue at full length (label `long`): the state after 10,000
// steps of the stability scenario is identical across two runs, across 1 and 2 OpenMP threads,
// and for an env run in a batch of 16 vs 4096, in float and in double.
//
// How the runs cover it (each env's hash compared, env ids equal across batches):
//   big     : the big batch, 2 threads (with the static schedule, thread 1 steps the upper half)
//   small_1 : 32 envs, 1 thread        -> vs big: batch 32 vs big, 1 vs 2 threads
//   small_2 : 32 envs, 2 threads       -> block 1 (envs 16..31) now stepped by thread 1
//   repeat  : 32 envs, 1 thread again  -> two runs
//   batch16 : 16 envs, 1 thread        -> batch 16 vs big
// Float uses the spec's 4096 envs (41M env-steps; measured on the shared 2-core machine: 882 s at
// 46k env-steps/s with 2 threads, 945 s for the whole case). Double at 4096 x 10,000 would take
// about an hour here (11k env-steps/s with 2 threads), so its big batch is 512 envs (5.1M
// env-steps: 469 s, 543 s for the case); that still puts envs 256..511 on the second thread (in
// double every env is a block of its own, so batch size can only matter through scheduling).
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <set>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

constexpr int kSteps = 10000;

const Model& humanoid() {
  static const Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  return model;
}

template <class Real>
BatchState<Real> run_scenario(int envs, int threads, double* seconds = nullptr) {
  omp_set_num_threads(threads);
  Simulator<Real> sim(humanoid(), StepConfig{});
  BatchState<Real> state = sim.make_state(envs);
  const PdScenario scenario;
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < kSteps; ++s) {
    update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
  }
  if (seconds)
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return state;
}

template <class Real>
int mismatches(const BatchState<Real>& a, const BatchState<Real>& b, int envs) {
  int n = 0;
  for (int e = 0; e < envs; ++e) n += env_state_hash(a, e) != env_state_hash(b, e);
  return n;
}

template <class Real>
void check_full_length(int big_envs) {
  const char* precision = sizeof(Real) == 8 ? "double" : "float";
  double big_seconds = 0.0;
  const BatchState<Real> big = run_scenario<Real>(big_envs, 2, &big_seconds);
  const BatchState<Real> small_1 = run_scenario<Real>(32, 1);
  const BatchState<Real> small_2 = run_scenario<Real>(32, 2);
  const BatchState<Real> repeat = run_scenario<Real>(32, 1);
  const BatchState<Real> batch16 = run_scenario<Real>(16, 1);

  std::set<std::uint64_t> distinct;
  for (int e = 0; e < big_envs; ++e) distinct.insert(env_state_hash(big, e));
  const int vs_small_1 = mismatches(small_1, big, 32), vs_small_2 = mismatches(small_2, big, 32);
  const int vs_repeat = mismatches(repeat, small_1, 32), vs_batch16 = mismatches(batch16, big, 16);
  std::printf(
      "%s, %d steps: big batch %d envs (2 threads, %.0f s, %.0f env-steps/s), hash %016llx, "
      "%zu distinct env hashes, flagged %d\n",
      precision, kSteps, big_envs, big_seconds,
      big_envs * static_cast<double>(kSteps) / big_seconds,
      static_cast<unsigned long long>(batch_state_hash(big)), distinct.size(), big.flagged_count());
  std::printf(
      "%s: env hash mismatches: 32 envs/1 thread vs big %d, 32 envs/2 threads vs big %d, "
      "repeat vs first 32-env run %d, 16 envs vs big %d; 32-env batch hash %016llx / %016llx / "
      "%016llx\n",
      precision, vs_small_1, vs_small_2, vs_repeat, vs_batch16,
      static_cast<unsigned long long>(batch_state_hash(small_1)),
      static_cast<unsigned long long>(batch_state_hash(small_2)),
      static_cast<unsigned long long>(batch_state_hash(repeat)));
  EXPECT_EQ(static_cast<int>(distinct.size()),
            big_envs);  // the envs really run different trajectories
  EXPECT_EQ(vs_small_1, 0);
  EXPECT_EQ(vs_small_2, 0);
  EXPECT_EQ(vs_repeat, 0);
  EXPECT_EQ(vs_batch16, 0);
  EXPECT_EQ(batch_state_hash(small_1), batch_state_hash(small_2));
  EXPECT_EQ(batch_state_hash(small_1), batch_state_hash(repeat));
  // A flagged lane freezes, which would make agreement trivially easy for it: the compared envs
  // must all be unflagged. Flags elsewhere in the big batch are a stability matter
  // (stability_long_test.cpp), reported here with the step at which each env stopped.
  for (int e = 0; e < 32; ++e)
    EXPECT_EQ(big.flagged[e], 0) << "compared env " << e << " is flagged";
  for (int e = 0; e < big_envs; ++e) {
    if (big.flagged[e]) {
      std::printf("%s: env %d of the big batch flagged after %llu steps\n", precision, e,
                  static_cast<unsigned long long>(big.steps[e]));
    }
  }
}

TEST(DeterminismLong, TenThousandStepsFloatBatch4096) { check_full_length<float>(4096); }
TEST(DeterminismLong, TenThousandStepsDoubleBatch512) { check_full_length<double>(512); }

}  // namespace
}  // namespace mpyr::engine
