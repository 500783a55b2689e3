// `mpyr bench pyramid`: the decoders of a three-level pyramid (compact and paper profiles, seeded
// random weights) per control step in the steady state (envs spread evenly over the phases of a
// 10-step z3 block, so D3 runs for 2/10 of them each step, D2 and D1 for all), three ways in one
// run: the fused runtime (PyramidRuntime: one LevelPass per step over exactly the due rows), every
// decoder over all envs every step ("per level"), and each env alone through its own chain
// ("per env", batch-1 calls, timed on a subset of envs and scaled). Decoder time per control step,
// GFLOP/s of the work the fused pass needs, and a large sgemm's GFLOP/s measured in the same run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "nn/gemm.hpp"
#include "nn/random.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::apps {
namespace {

using Clock = std::chrono::steady_clock;
pyramid::PyramidModel random_pyramid(const std::string& profile) {
  pyramid::PyramidModel model;
  for (int l = 1; l <= 3; ++l) {
    pyramid::LevelSpec spec;
    spec.level = l;
    spec.horizon = l == 1 ? 1 : l == 2 ? 5 : 10;
    spec.phases = l == 1 ? 0 : l == 2 ? 5 : 2;
    spec.output_dim = l == 1 ? 69 : 32;
    pyramid::LatentLevel level(spec, pyramid::level_sizes(profile, l));
    level.init(static_cast<uint64_t>(l));
    model.add_level(std::move(level));
  }
  return model;
}

// sgemm GFLOP/s on a square problem, best of a few repetitions.
double gemm_peak(int size) {
  std::vector<float> a(static_cast<size_t>(size) * size, 0.5f), b(a.size(), 0.25f), c(a.size());
  double best = 1e30;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = Clock::now();
    nn::gemm(nn::Trans::No, nn::Trans::No, size, size, size, 1.0f, a.data(), size, b.data(), size,
             0.0f, c.data(), size);
    best = std::min(best, rl::seconds_since(t0));
  }
  return 2.0 * size * size * static_cast<double>(size) / best / 1e9;
}

struct Timing {
  double fused_ms = 0.0, per_level_ms = 0.0, per_env_ms = 0.0, fused_gflop = 0.0;
};

Timing measure(pyramid::PyramidModel& model, int envs, int per_env_subset, int cycles) {
  Timing timing;
  std::vector<float> proprio(static_cast<size_t>(envs) * 358),
      actions(static_cast<size_t>(envs) * 69);
  nn::Random random(3);
  for (float& v : proprio) v = static_cast<float>(random.normal());
  pyramid::PyramidRuntime runtime(model, 3, envs);
  // spread the envs over the block's phases: env e starts its first block e % 10 steps late
  std::vector<uint8_t> started(static_cast<size_t>(envs), 0);
  for (int shift = 1; shift < 10; ++shift) {
    for (int e = 0; e < envs; ++e) started[static_cast<size_t>(e)] = e % 10 == shift;
    runtime.step(proprio.data(), actions.data());
    runtime.begin_episodes(started.data());
  }
  double flops = 0.0;
  auto t0 = Clock::now();
  for (int step = 0; step < 10 * cycles; ++step) {
    runtime.step(proprio.data(), actions.data());
    for (int l = 1; l <= 3; ++l)
      flops +=
          model.level(l).decoder().forward_flops(static_cast<int>(runtime.decoded_envs(l).size()));
  }
  const double fused = rl::seconds_since(t0) / (10.0 * cycles);
  timing.fused_ms = 1e3 * fused;
  timing.fused_gflop = flops / (10.0 * cycles) / fused / 1e9;

  // every decoder over all envs every step
  std::vector<std::vector<float>> inputs(4);
  for (int l = 1; l <= 3; ++l)
    inputs[static_cast<size_t>(l)].assign(
        static_cast<size_t>(envs) * model.level(l).decoder().input_size(), 0.1f);
  t0 = Clock::now();
  for (int step = 0; step < 10 * cycles; ++step)
    for (int l = 3; l >= 1; --l)
      model.level(l).decoder().infer(inputs[static_cast<size_t>(l)].data(), envs);
  timing.per_level_ms = 1e3 * rl::seconds_since(t0) / (10.0 * cycles);

  // each env alone (batch 1) through the decoders due at its phase, on a subset, scaled
  const int subset = std::min(envs, per_env_subset);
  t0 = Clock::now();
  for (int step = 0; step < 10; ++step)
    for (int e = 0; e < subset; ++e) {
      const int k = (step + e) % 10;
      if (k % 5 == 0) model.level(3).decoder().infer(inputs[3].data(), 1);
      model.level(2).decoder().infer(inputs[2].data(), 1);
      model.level(1).decoder().infer(inputs[1].data(), 1);
    }
  timing.per_env_ms = 1e3 * rl::seconds_since(t0) / 10.0 * (static_cast<double>(envs) / subset);
  return timing;
}

struct BenchOptions {
  bool json = false;
  int cycles = 2;
  std::string envs = "512,2048,8192";
  EngineOptions engine;  // --threads
};

int bench_pyramid(const BenchOptions& o) {
  const bool json = o.json;
  const int cycles = o.cycles;
  const std::string& env_list = o.envs;
  std::vector<int> env_counts;
  for (size_t start = 0; start < env_list.size();) {
    const size_t comma = std::min(env_list.find(',', start), env_list.size());
    const long count = std::strtol(env_list.substr(start, comma - start).c_str(), nullptr, 10);
    if (count <= 0 || count > (1 << 20))
      throw cli::UsageError("bench pyramid: --envs takes counts such as 512,2048, got '" +
                            env_list + "'");
    env_counts.push_back(static_cast<int>(count));
    start = comma + 1;
  }
  const EngineOptions& engine = o.engine;
  finish_engine_options(engine);
  const double peak = gemm_peak(2048);
  std::string out = "{\"threads\": " + std::to_string(engine.threads) +
                    ", \"sgemm_2048_gflops\": " + std::to_string(peak) + ", \"results\": [";
  if (!json)
    std::printf("sgemm 2048^3: %.1f GFLOP/s (%d threads)\n%-8s %6s %12s %14s %12s %10s %12s %12s\n",
                peak, engine.threads, "profile", "envs", "fused ms", "per-level ms", "per-env ms",
                "GFLOP/s", "vs level", "vs env");
  bool first = true;
  for (const std::string profile : {"compact", "paper"}) {
    pyramid::PyramidModel model = random_pyramid(profile);
    for (const int envs : env_counts) {
      const Timing t = measure(model, envs, profile == "paper" ? 16 : 128,
                               profile == "paper" && envs == 8192 ? 1 : cycles);
      char line[512];
      std::snprintf(line, sizeof(line),
                    "%s{\"profile\": \"%s\", \"envs\": %d, \"fused_ms_per_step\": %.3f, "
                    "\"per_level_ms_per_step\": %.3f, "
                    "\"per_env_ms_per_step\": %.3f, \"fused_gflops\": %.1f, "
                    "\"fused_share_of_sgemm_peak\": %.3f}",
                    first ? "" : ", ", profile.c_str(), envs, t.fused_ms, t.per_level_ms,
                    t.per_env_ms, t.fused_gflop, t.fused_gflop / peak);
      out += line;
      first = false;
      if (!json)
        std::printf("%-8s %6d %12.3f %14.3f %12.1f %10.1f %11.2fx %11.1fx\n", profile.c_str(), envs,
                    t.fused_ms, t.per_level_ms, t.per_env_ms, t.fused_gflop,
                    t.per_level_ms / t.fused_ms, t.per_env_ms / t.fused_ms);
    }
  }
  if (json) std::printf("%s]}\n", out.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  cli::add_flag(app, "json", o->json, "print the results as one JSON object");
  cli::add_string(app, "envs", o->envs, "env counts, each in [1, 1048576]", "N,...");
  cli::add_int(app, "cycles", o->cycles, 1, 1000, "decision cycles timed");
  add_engine_options(app, o->engine);
  return [o](const cli::Invocation&) { return bench_pyramid(*o); };
}

const cli::Registrar registrar(
    {"bench pyramid",
     "decoder time per control step: fused pass vs per level vs per env, compact and paper "
     "profiles",
     setup});

}  // namespace
}  // namespace mpyr::apps
