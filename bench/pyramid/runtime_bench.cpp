// The fused pyramid pass of one control step (compact profile, three levels, envs spread over the
// z3 block's phases) against running every decoder over all envs. Argument: number of envs.
#include <benchmark/benchmark.h>

#include <vector>

#include "pyramid/pyramid_runtime.hpp"

namespace {

using namespace mpyr::pyramid;

PyramidModel compact_pyramid() {
  PyramidModel model;
  for (int l = 1; l <= 3; ++l) {
    LevelSpec spec;
    spec.level = l;
    spec.horizon = l == 1 ? 1 : l == 2 ? 5 : 10;
    spec.phases = l == 1 ? 0 : l == 2 ? 5 : 2;
    spec.output_dim = l == 1 ? 69 : 32;
    LatentLevel level(spec, level_sizes("compact", l));
    level.init(static_cast<uint64_t>(l));
    model.add_level(std::move(level));
  }
  return model;
}

void BM_FusedPass(benchmark::State& state) {
  const int envs = static_cast<int>(state.range(0));
  PyramidModel model = compact_pyramid();
  PyramidRuntime runtime(model, 3, envs);
  std::vector<float> proprio(static_cast<size_t>(envs) * 358, 0.1f),
      actions(static_cast<size_t>(envs) * 69);
  std::vector<uint8_t> started(static_cast<size_t>(envs));
  for (int shift = 1; shift < 10; ++shift) {  // spread the envs over the phases
    for (int e = 0; e < envs; ++e) started[static_cast<size_t>(e)] = e % 10 == shift;
    runtime.step(proprio.data(), actions.data());
    runtime.begin_episodes(started.data());
  }
  for (auto _ : state) {
    runtime.step(proprio.data(), actions.data());
    benchmark::ClobberMemory();
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(envs), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_EveryDecoderOverAllEnvs(benchmark::State& state) {
  const int envs = static_cast<int>(state.range(0));
  PyramidModel model = compact_pyramid();
  std::vector<std::vector<float>> inputs(4);
  for (int l = 1; l <= 3; ++l)
    inputs[static_cast<size_t>(l)].assign(
        static_cast<size_t>(envs) * model.level(l).decoder().input_size(), 0.1f);
  for (auto _ : state) {
    for (int l = 3; l >= 1; --l)
      model.level(l).decoder().infer(inputs[static_cast<size_t>(l)].data(), envs);
    benchmark::ClobberMemory();
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(envs), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_FusedPass)
    ->Arg(512)
    ->Arg(2048)
    ->Arg(8192)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_EveryDecoderOverAllEnvs)
    ->Arg(512)
    ->Arg(2048)
    ->Arg(8192)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
