// Options shared by the commands that simulate (sim, replay-hash, bench physics): model file,
// precision, threads, seed, gain scale; and loading the bundled humanoid by default.
#pragma once

#include <cstdint>
#include <string>

#include "apps/cli.hpp"
#include "engine/model.hpp"
#include "engine/step.hpp"

namespace mpyr::apps {

struct EngineOptions {
  std::string model_path;
  std::string precision = "float";
  int threads = 1;
  std::uint64_t seed = 1;
  engine::StepConfig config;
};

// Path of the bundled Z-up SMPL humanoid (found relative to the executable or the source tree).
std::string default_model_path();

// Declares --model, --precision, --threads, --seed, --gain-scale, --dt, --no-contacts and
// --no-self-collision on `app`, bound to `options` (whose values are the defaults).
void add_engine_options(CLI::App& app, EngineOptions& options);
// After the parse: sets the options' thread count (set_thread_count).
void finish_engine_options(const EngineOptions& options);

// One thread count for everything: the engine's OpenMP blocks (for the calling thread), nn's
// GEMM partitions and loops.
void set_thread_count(int threads);

engine::Model load_model(const EngineOptions& options);

}  // namespace mpyr::apps
