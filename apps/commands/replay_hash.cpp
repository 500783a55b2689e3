// `mpyr replay-hash`: runs the stability scenario (random PD targets, engine/pd_scenario.hpp) for a
// fixed number of steps and prints the final batch state hash as one line of 16 hex digits, so
// that determinism can be checked across runs, thread counts and batch sizes from the shell
// (apps/replay.hpp; the Python module's replay_hash() prints the same).
#include <cstdio>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "apps/replay.hpp"

namespace mpyr::apps {
namespace {

int replay_hash_main(cli::Args& args) {
  const EngineOptions options = parse_engine_options(args);
  ReplayOptions replay;
  replay.envs = static_cast<int>(args.get_int("envs", 16, 1, 1 << 20));
  replay.steps = args.get_int("steps", 1000, 0, 1L << 40);
  replay.record = args.get_optional("record");
  replay.record_envs = static_cast<int>(args.get_int("record-envs", 4, 1, 64));
  args.finish();

  const ReplayResult result = run_replay(options, replay);
  if (replay.record) std::fprintf(stderr, "replay-hash: trajectory %s\n", replay.record->c_str());
  // stdout carries only the hash so that scripts can compare it verbatim; flagged lanes are part
  // of the replayed state (frozen at their last good step) but worth a word on stderr.
  if (result.flagged)
    std::fprintf(stderr, "replay-hash: %d of %d envs flagged\n", result.flagged, replay.envs);
  std::printf("%016llx\n", static_cast<unsigned long long>(result.hash));
  return 0;
}

const cli::Registrar registrar(
    {"replay-hash",
     "--envs N --steps S [--threads T] [--precision float|double] [--seed K] [--record FILE [--record-envs E]] "
     "[--model FILE] [--gain-scale G] [--dt H] [--no-contacts] [--no-self-collision]",
     "run the stability scenario for S steps and print the final state hash (16 hex digits)",
     replay_hash_main});

}  // namespace
}  // namespace mpyr::apps
