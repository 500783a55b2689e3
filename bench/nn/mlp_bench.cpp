// MLP forward and forward+backward on the networks, batches and thread counts.
// Arguments: network index (0 actor, 1 decoder, 2 compact), batch, threads.
#include <benchmark/benchmark.h>

#include <vector>

#include "nn/gemm.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"

namespace {

const std::vector<std::vector<int>> kNetworks = {
    {358, 2048, 1024, 512, 32},   // downstream actor
    {390, 3096, 2048, 1024, 69},  // first decoder's action head (32 latent + 358 proprio)
    {358, 512, 256, 32},          // compact actor
};

void run_mlp(benchmark::State& state, bool backward) {
  const auto& sizes = kNetworks[static_cast<size_t>(state.range(0))];
  const int batch = static_cast<int>(state.range(1));
  mpyr::nn::set_num_threads(static_cast<int>(state.range(2)));
  mpyr::nn::Mlp<float> mlp({sizes});
  mlp.init(1);
  mlp.reserve(batch);
  mpyr::nn::Random random(2);
  std::vector<float> input(static_cast<size_t>(batch) * sizes.front());
  std::vector<float> d_output(static_cast<size_t>(batch) * sizes.back());
  for (float& v : input) v = static_cast<float>(random.normal());
  for (float& v : d_output) v = static_cast<float>(random.normal());
  for (auto _ : state) {
    if (backward) {
      benchmark::DoNotOptimize(mlp.forward(input.data(), batch));
      mlp.backward(d_output.data(), nullptr, false);
    } else {
      benchmark::DoNotOptimize(mlp.infer(input.data(), batch));
    }
    benchmark::ClobberMemory();
  }
  const double flops = mlp.forward_flops(batch) + (backward ? mlp.backward_flops(batch, false) : 0);
  state.counters["GFLOPS"] =
      benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  mpyr::nn::set_num_threads(1);
}

void BM_MlpForward(benchmark::State& state) { run_mlp(state, false); }
void BM_MlpForwardBackward(benchmark::State& state) { run_mlp(state, true); }

void arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"net", "batch", "threads"});
  for (int threads : {1, 2})
    for (int net : {0, 1, 2})
      for (int batch : {512, 1024, 4096}) b->Args({net, batch, threads});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_MlpForward)->Apply(arguments);
BENCHMARK(BM_MlpForwardBackward)->Apply(arguments);

}  // namespace
