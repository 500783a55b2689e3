// `mpyr sim`: runs the stability scenario (random PD targets on the SMPL humanoid) for a batch,
// prints throughput, flagged lanes and the determinism hash, and can record a trajectory.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/trajectory.hpp"
#include "rl/progress_bar.hpp"

namespace mpyr::apps {
namespace {

struct SimOptions {
  int envs = 256;
  double seconds = 10.0;
  std::optional<std::string> record;
  int record_envs = 4;
  bool fail_on_flagged = false;
};

template <class Real>
int run_sim(const SimOptions& o, const EngineOptions& options) {
  const int envs = o.envs;
  const double seconds = o.seconds;
  const auto& record = o.record;
  const int record_envs = o.record_envs;
  const bool fail_on_flagged = o.fail_on_flagged;

  engine::Simulator<Real> sim(load_model(options), options.config);
  auto state = sim.make_state(envs);
  engine::PdScenario scenario;
  scenario.seed = options.seed;
  const long steps = static_cast<long>(seconds / options.config.timestep + 0.5);
  engine::TrajectoryRecorder recorder(sim.model(), std::min(record_envs, envs), options.config.timestep);

  std::fprintf(stderr, "sim: %d envs x %ld steps (%.1f s simulated, dt %.6f s, %s, %d threads)\n", envs, steps,
               seconds, options.config.timestep, options.precision.c_str(), options.threads);
  rl::ProgressBar progress("sim", steps);
  const auto start = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) {
    engine::update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
    if (record) recorder.capture(state);
    progress.update(s + 1);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();
  const int flagged = state.flagged_count();
  long overflow = 0;
  long substepped = 0;
  for (int e = 0; e < envs; ++e) overflow += state.contact_overflow[e];
  for (int e = 0; e < envs; ++e) substepped += state.substepped[e];
  const double rate = static_cast<double>(envs) * steps / wall;
  std::printf("env_steps_per_s %.0f\nwall_s %.3f\nflagged_envs %d\ncontact_overflow %ld\nsubstepped_env_steps %ld\nstate_hash %016llx\n",
              rate, wall, flagged, overflow, substepped, static_cast<unsigned long long>(engine::batch_state_hash(state)));
  if (record) {
    recorder.write(*record);
    std::printf("trajectory %s\n", record->c_str());
  }
  if (flagged > 0) {
    // A flagged lane diverged (non-finite or beyond the speed bounds) and was frozen at its last
    // good state; the others ran on untouched. Rare at these gains: docs/physics.md.
    std::fprintf(stderr, "sim: %d of %d envs flagged and frozen (see docs/physics.md)\n", flagged, envs);
  }
  return (fail_on_flagged && flagged > 0) ? 3 : 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  auto engine = std::make_shared<EngineOptions>();
  cli::add_int(app, "envs", o->envs, 1, 1 << 20, "envs simulated at once");
  cli::add_number(app, "seconds", o->seconds, 0.0, 1e6, "simulated time");
  cli::add_optional(app, "record", o->record, "record the first envs (a trajectory)", "FILE.traj");
  cli::add_int(app, "record-envs", o->record_envs, 1, 64, "envs recorded");
  cli::add_flag(app, "fail-on-flagged", o->fail_on_flagged,
                "exit with status 3 when a lane was flagged and frozen");
  add_engine_options(app, *engine);
  return [o, engine](const cli::Invocation&) {
    finish_engine_options(*engine);
    return engine->precision == "double" ? run_sim<double>(*o, *engine)
                                         : run_sim<float>(*o, *engine);
  };
}

const cli::Registrar registrar(
    {"sim", "simulate the stability scenario: random PD targets on the SMPL humanoid", setup});

}  // namespace
}  // namespace mpyr::apps
