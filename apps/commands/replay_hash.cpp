// `mpyr replay-hash`: runs the stability scenario (random PD targets, engine/pd_scenario.hpp) for a
// fixed number of steps and prints the final batch state hash as one line of 16 hex digits, so
// that determinism can be checked across runs, thread counts and batch sizes from the shell.
#include <algorithm>
#include <cstdio>

#include "apps/cli.hpp"
#include "engine/trajectory.hpp"
#include "apps/engine_setup.hpp"
#include "engine/pd_scenario.hpp"

namespace mpyr::apps {
namespace {

template <class Real>
int run_replay_hash(cli::Args& args, const EngineOptions& options) {
  const int envs = static_cast<int>(args.get_int("envs", 16, 1, 1 << 20));
  const long steps = args.get_int("steps", 1000, 0, 1L << 40);
  const auto record = args.get_optional("record");
  const int record_envs = static_cast<int>(args.get_int("record-envs", 4, 1, 64));
  args.finish();

  engine::Simulator<Real> sim(load_model(options), options.config);
  auto state = sim.make_state(envs);
  engine::PdScenario scenario;
  scenario.seed = options.seed;
  engine::TrajectoryRecorder recorder(sim.model(), std::min(record_envs, envs), options.config.timestep);
  for (long s = 0; s < steps; ++s) {
    engine::update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
    if (record) recorder.capture(state);
  }
  if (record) {
    recorder.write(*record);
    std::fprintf(stderr, "replay-hash: trajectory %s\n", record->c_str());
  }
  const int flagged = state.flagged_count();
  // stdout carries only the hash so that scripts can compare it verbatim; flagged lanes are part
  // of the replayed state (frozen at their last good step) but worth a word on stderr.
  if (flagged) std::fprintf(stderr, "replay-hash: %d of %d envs flagged\n", flagged, envs);
  std::printf("%016llx\n", static_cast<unsigned long long>(engine::batch_state_hash(state)));
  return 0;
}

int replay_hash_main(cli::Args& args) {
  const EngineOptions options = parse_engine_options(args);
  return options.precision == "double" ? run_replay_hash<double>(args, options)
                                       : run_replay_hash<float>(args, options);
}

const cli::Registrar registrar(
    {"replay-hash",
     "--envs N --steps S [--threads T] [--precision float|double] [--seed K] [--record FILE [--record-envs E]] "
     "[--model FILE] [--gain-scale G] [--dt H] [--no-contacts] [--no-self-collision]",
     "run the stability scenario for S steps and print the final state hash (16 hex digits)",
     replay_hash_main});

}  // namespace
}  // namespace mpyr::apps
