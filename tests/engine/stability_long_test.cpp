// The stability scenario of the engine issue (label `long`): the SMPL humanoid with the PHC gains
// (kp = user[0], kd = user[1] of each hinge), random PD targets resampled every 4 steps (std 0.3
// rad around the rest pose), dt = 1/120, contacts and joint limits on: 10^6 env-steps with no
// non-finite value and no flagged lane; then the same with gains four times stiffer.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

// 256 envs x 3907 steps = 1,000,192 env-steps: 32.6 s of simulated time per env, long enough
// for every env to fall, lie, kick and get up against the random targets many times over.
constexpr int kEnvs = 256;
constexpr int kSteps = 3907;

Model humanoid() { return load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"); }

struct StabilityReport {
  int flagged = 0;
  int non_finite = 0;         // envs with a non-finite qpos/qvel entry at any check
  long first_flag_step = -1;  // step at which the first lane was flagged
  long contact_overflow = 0;  // contact candidates dropped for lack of slots, all envs
  long substepped = 0;        // env-steps taken as substeps (StepConfig::substeps)
  int envs = 0;
  long steps = 0;
  double seconds = 0.0;
};

template <class Real>
StabilityReport run_stability(const Model& model, const StepConfig& config,
                              const PdScenario& scenario = PdScenario{},  // seed 1, std 0.3 rad, every 4 steps
                              int envs = kEnvs, long steps = kSteps) {
  omp_set_num_threads(2);
  Simulator<Real> sim(model, config);
  auto state = sim.make_state(envs);
  EXPECT_DOUBLE_EQ(scenario.target_std, 0.3);
  StabilityReport r;
  r.envs = envs;
  r.steps = steps;
  std::vector<std::uint8_t> bad(envs, 0);
  auto check_finite = [&]() {
    for (int e = 0; e < envs; ++e) {
      for (int i = 0; i < model.nq && !bad[e]; ++i) bad[e] = !std::isfinite(state.q(i, e));
      for (int i = 0; i < model.nv && !bad[e]; ++i) bad[e] = !std::isfinite(state.v(i, e));
    }
  };
  const auto start = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) {
    update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
    if (r.first_flag_step < 0) {
      for (int e = 0; e < envs; ++e)
        if (state.flagged[e]) r.first_flag_step = s;
    }
    if (s % 100 == 99) check_finite();
  }
  check_finite();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int e = 0; e < envs; ++e) {
    r.flagged += state.flagged[e];
    r.non_finite += bad[e];
    r.contact_overflow += state.contact_overflow[e];
    r.substepped += state.substepped[e];
  }
  return r;
}

void print_report(const char* label, const StabilityReport& r) {
  std::printf(
      "%s: %ld env-steps, flagged envs %d, non-finite envs %d, first flag at step %ld, contact "
      "overflow %ld, substepped env-steps %ld, %.1f s (%.0f env-steps/s, 2 threads)\n",
      label, static_cast<long>(r.envs) * r.steps, r.flagged, r.non_finite, r.first_flag_step,
      r.contact_overflow, r.substepped, r.seconds, r.envs * static_cast<double>(r.steps) / r.seconds);
}

TEST(Stability, PhcGainsMillionEnvStepsFloat) {
  const StabilityReport r = run_stability<float>(humanoid(), StepConfig{});
  print_report("float, gain scale 1", r);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.flagged, 0);
}

// The soak: 4096 envs x 24,415 steps = 100,003,840 env-steps (203 s of simulated time per env).
// Before the adaptive substeps about one env in 5-10 M env-steps was flagged (docs/physics.md).
TEST(Stability, PhcGainsHundredMillionEnvStepsFloat) {
  const StabilityReport r = run_stability<float>(humanoid(), StepConfig{}, PdScenario{}, 4096, 24415);
  print_report("float, gain scale 1, soak", r);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.flagged, 0);
}

// The reference path on the same scenario (it is a different trajectory after a few hundred
// steps: chaos amplifies the float/double rounding difference, so it is a second sample).
TEST(Stability, PhcGainsMillionEnvStepsDouble) {
  const StabilityReport r = run_stability<double>(humanoid(), StepConfig{});
  print_report("double, gain scale 1", r);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.flagged, 0);
}

// "Gains four times stiffer". StepConfig::gain_scale multiplies kp and kd together: the PD time
// constant kd/kp is unchanged, the natural frequency doubles and the damping ratio
// kd / (2 sqrt(kp I)) doubles too. That is the reading ("gains", plural) and the one
// `mpyr sim --gain-scale 4` and the benchmark use, so it is the test of record. Scaling kp alone
// is the harder case for the integrator (same frequency doubling, damping ratio halved); it is
// checked as well, by editing the model's kp before building the simulator.
// Measured (docs/physics.md): PHC gains 0 flagged (float and double), gain_scale 4 0 flagged,
// kp x4 alone 169 of 256 flagged before the adaptive substeps, 0 with them. The kp-only failure
// was numerical: it happened without contacts, limits or torque limits, in double too, and went
// away at dt 1/480 with the same target schedule.
TEST(Stability, FourTimesStifferGainsMillionEnvStepsFloat) {
  StepConfig config;
  config.gain_scale = 4.0;
  const StabilityReport r = run_stability<float>(humanoid(), config);
  print_report("float, gain scale 4 (kp and kd x4)", r);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.flagged, 0);
}

// kp x4 with kd unchanged at dt 1/120, the case: 169 of 256 envs flagged (the first at
// step 17) before the adaptive substeps. The default substeps (8 past 0.75 rad, tuned to the PHC
// gains, where they cost nothing measurable) leave 7 flagged; a servo this stiff wants them from
// 0.5 rad, 4 of them, which hold every env (about 40 % of the env-steps substep; docs/physics.md).
TEST(Stability, FourTimesStifferKpOnlyMillionEnvStepsFloat) {
  Model model = humanoid();
  for (double& kp : model.joint_kp) kp *= 4.0;
  StepConfig config;
  config.substeps = 4;
  config.substep_angle = 0.5;
  const StabilityReport r = run_stability<float>(model, config);
  print_report("float, kp x4, kd x1, dt 1/120", r);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.flagged, 0);
}

// kp x4 with kd unchanged, at the step a user would take for a servo that stiff: dt 1/240 with the
// targets still resampled at 30 Hz (every 8 steps). MuJoCo 2.2.2 does not hold even the unscaled
// gains at dt 1/120 with either of its integrators (docs/physics.md, "Stiffer servos").
TEST(Stability, FourTimesStifferKpOnlyAtHalfTheStepMillionEnvStepsFloat) {
  Model model = humanoid();
  for (double& kp : model.joint_kp) kp *= 4.0;
  StepConfig config;
  config.timestep = 1.0 / 240.0;
  PdScenario scenario;
  scenario.resample_every = 8;
  const StabilityReport r = run_stability<float>(model, config, scenario);
  print_report("float, kp x4, kd x1, dt 1/240", r);
  EXPECT_EQ(r.non_finite, 0);
  EXPECT_EQ(r.flagged, 0);
}

}  // namespace
}  // namespace mpyr::engine
