// `mpyr replay-hash`: runs the stability scenario (random PD targets, engine/pd_scenario.hpp) for a
// fixed number of steps and prints the final batch state hash as one line of 16 hex digits, so
// that determinism can be checked across runs, thread counts and batch sizes from the shell
// (apps/replay.hpp; the Python module's replay_hash() prints the same).
#include <cstdio>
#include <memory>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "apps/replay.hpp"

namespace mpyr::apps {
namespace {

struct Options {
  EngineOptions engine;
  ReplayOptions replay;
};

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  cli::add_int(app, "envs", o->replay.envs, 1, 1 << 20, "envs stepped at once");
  cli::add_int(app, "steps", o->replay.steps, 0, 1L << 40, "physics steps");
  cli::add_optional(app, "record", o->replay.record, "record the first envs (a trajectory)",
                    "FILE.traj");
  cli::add_int(app, "record-envs", o->replay.record_envs, 1, 64, "envs recorded");
  add_engine_options(app, o->engine);
  return [o](const cli::Invocation&) {
    finish_engine_options(o->engine);
    const ReplayOptions& replay = o->replay;
    const ReplayResult result = run_replay(o->engine, replay);
    if (replay.record) std::fprintf(stderr, "replay-hash: trajectory %s\n", replay.record->c_str());
    // stdout carries only the hash so that scripts can compare it verbatim; flagged lanes are part
    // of the replayed state (frozen at their last good step) but worth a word on stderr.
    if (result.flagged)
      std::fprintf(stderr, "replay-hash: %d of %d envs flagged\n", result.flagged, replay.envs);
    std::printf("%016llx\n", static_cast<unsigned long long>(result.hash));
    return 0;
  };
}

const cli::Registrar registrar(
    {"replay-hash",
     "run the stability scenario for S steps and print the final state hash (16 hex digits)",
     setup});

}  // namespace
}  // namespace mpyr::apps
