// `mpyr sim`: runs the stability scenario (random PD targets on the SMPL humanoid) for a batch,
// prints throughput, flagged lanes and the determinism hash, and can record a trajectory.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "rl/progress_bar.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/trajectory.hpp"

namespace mpyr::apps {
namespace {

template <class Real>
int run_sim(cli::Args& args, const EngineOptions& options) {
  const int envs = static_cast<int>(args.get_int("envs", 256, 1, 1 << 20));
  const double seconds = args.get_double("seconds", 10.0, 0.0, 1e6);
  const auto record = args.get_optional("record");
  const int record_envs = static_cast<int>(args.get_int("record-envs", 4, 1, 64));
  const bool fail_on_flagged = args.flag("fail-on-flagged");
  args.finish();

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
  for (int e = 0; e < envs; ++e) overflow += state.contact_overflow[e];
  const double rate = static_cast<double>(envs) * steps / wall;
  std::printf("env_steps_per_s %.0f\nwall_s %.3f\nflagged_envs %d\ncontact_overflow %ld\nstate_hash %016llx\n", rate,
              wall, flagged, overflow, static_cast<unsigned long long>(engine::batch_state_hash(state)));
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

int sim_main(cli::Args& args) {
  const EngineOptions options = parse_engine_options(args);
  return options.precision == "double" ? run_sim<double>(args, options) : run_sim<float>(args, options);
}

const cli::Registrar registrar({"sim",
                                "--envs N --seconds S [--threads T] [--precision float|double] [--seed K] "
                                "[--record FILE [--record-envs E]] [--model FILE] [--gain-scale G] [--fail-on-flagged]",
                                "simulate the stability scenario: random PD targets on the SMPL humanoid", sim_main});

}  // namespace
}  // namespace mpyr::apps
