// sgemm of every compiled backend on the MLP layer shapes through nn::gemm (its fixed row parts,
// one backend thread each): the measurement behind the default backend (docs/nn.md). Arguments:
// backend index, m, n, k, threads. BM_GemmParts puts nn::gemm's parts side by side with the
// backend's own threading on the teacher's update shapes.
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
  const std::string original(mpyr::nn::gemm_backend().name);
  mpyr::nn::set_gemm_backend(backend.name);
  const int m = static_cast<int>(state.range(1)), n = static_cast<int>(state.range(2)),
            k = static_cast<int>(state.range(3));
  mpyr::nn::set_num_threads(static_cast<int>(state.range(4)));
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f),
      c(static_cast<size_t>(m) * n);
  for (auto _ : state) {
    mpyr::nn::gemm(mpyr::nn::Trans::No, mpyr::nn::Trans::No, m, n, k, 1.0f, a.data(), k, b.data(),
                   n, 0.0f, c.data(), n);
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::string(backend.name));
  state.counters["GFLOPS"] =
      benchmark::Counter(2.0 * m * n * k * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  mpyr::nn::set_num_threads(1);
  mpyr::nn::set_gemm_backend(original);
}

// The default backend on the teacher's update GEMMs (minibatch 4096, 934 -> 256 -> 256): path 0
// calls it directly with its own OpenMP threading (thread-count dependent bits), path 1 goes
// through nn::gemm's fixed row parts (the same bits at any thread count). Arguments: path,
// trans_a, trans_b, m, n, k, threads.
void BM_GemmParts(benchmark::State& state) {
  using mpyr::nn::Trans;
  const bool parts = state.range(0) == 1;
  const Trans ta = state.range(1) ? Trans::Yes : Trans::No, tb = state.range(2) ? Trans::Yes : Trans::No;
  const int m = static_cast<int>(state.range(3)), n = static_cast<int>(state.range(4)),
            k = static_cast<int>(state.range(5)), threads = static_cast<int>(state.range(6));
  mpyr::nn::set_num_threads(threads);
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f),
      c(static_cast<size_t>(m) * n);
  const int lda = ta == Trans::Yes ? m : k, ldb = tb == Trans::Yes ? k : n;
  const mpyr::nn::GemmBackend& backend = mpyr::nn::gemm_backend();
  for (auto _ : state) {
    if (parts)
      mpyr::nn::gemm(ta, tb, m, n, k, 1.0f, a.data(), lda, b.data(), ldb, 0.0f, c.data(), n);
    else
      backend.sgemm(ta, tb, m, n, k, 1.0f, a.data(), lda, b.data(), ldb, 0.0f, c.data(), n);
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::string(backend.name) + (parts ? " nn::gemm parts" : " own threading"));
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

void teacher_shapes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"parts", "ta", "tb", "m", "n", "k", "threads"});
  const std::vector<std::vector<int64_t>> gemms = {
      {0, 0, 4096, 256, 934},  // forward, layer 1
      {0, 0, 4096, 256, 256},  // forward, layer 2
      {0, 1, 4096, 934, 256},  // input gradient of layer 1 (dY W^T)
      {1, 0, 934, 256, 4096},  // dW of layer 1 (X^T dY)
      {1, 0, 256, 256, 4096},  // dW of layer 2
      {1, 0, 256, 1, 4096},    // dW of the critic's output layer
  };
  for (int threads : {1, 2})
    for (const auto& g : gemms)
      for (int parts : {0, 1}) b->Args({parts, g[0], g[1], g[2], g[3], g[4], threads});
  b->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK(BM_Gemm)->Apply(shapes);
BENCHMARK(BM_GemmParts)->Apply(teacher_shapes);

}  // namespace
