// Raw sgemm of every compiled backend on the MLP layer shapes: the measurement behind the
// default backend (docs/nn.md). Arguments: backend index, m, n, k, threads.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "nn/gemm.hpp"

namespace {

void BM_Gemm(benchmark::State& state) {
  const auto backends = mpyr::nn::gemm_backends();
  const size_t index = static_cast<size_t>(state.range(0));
  if (index >= backends.size()) {
    state.SkipWithError("backend not compiled in");
    return;
  }
  const mpyr::nn::GemmBackend& backend = backends[index];
  const int m = static_cast<int>(state.range(1)), n = static_cast<int>(state.range(2)),
            k = static_cast<int>(state.range(3));
  mpyr::nn::set_num_threads(static_cast<int>(state.range(4)));
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f),
      c(static_cast<size_t>(m) * n);
  for (auto _ : state) {
    backend.sgemm(mpyr::nn::Trans::No, mpyr::nn::Trans::No, m, n, k, 1.0f, a.data(), k, b.data(), n,
                  0.0f, c.data(), n);
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::string(backend.name));
  state.counters["GFLOPS"] =
      benchmark::Counter(2.0 * m * n * k * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  mpyr::nn::set_num_threads(1);
}

void shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"backend", "m", "n", "k", "threads"});
  const std::vector<std::vector<int64_t>> layer_shapes = {
      {4096, 2048, 358},  {4096, 1024, 2048}, {4096, 3096, 390},
      {4096, 2048, 3096}, {1024, 512, 358},   {512, 256, 512},
  };
  for (int threads : {1, 2})
    for (const auto& shape : layer_shapes)
      for (int backend = 0; backend < 4; ++backend)
        b->Args({backend, shape[0], shape[1], shape[2], threads});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_Gemm)->Apply(shapes);

}  // namespace
