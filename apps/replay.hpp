// The replay of `mpyr replay-hash`: the stability scenario (random PD targets,
// engine/pd_scenario.hpp) from the reset state for a number of physics steps, and the final batch
// state hash (engine::batch_state_hash), identical across runs, thread counts and batch sizes.
// The Python module's replay_hash() runs the same function, so both print the same hash.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "apps/engine_setup.hpp"

namespace mpyr::apps {

struct ReplayOptions {
  int envs = 16;
  long steps = 1000;                  // physics steps
  std::optional<std::string> record;  // a trajectory file of the first record_envs envs
  int record_envs = 4;
};

struct ReplayResult {
  std::uint64_t hash = 0;
  int flagged = 0;  // lanes frozen at their last good step (part of the hashed state)
};

// At options.precision ("float" or "double"), options.seed and options.config.
ReplayResult run_replay(const EngineOptions& options, const ReplayOptions& replay);

}  // namespace mpyr::apps
