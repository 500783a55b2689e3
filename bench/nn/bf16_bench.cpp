// fp32 against bf16 GEMMs on one PPO minibatch step of the tracking teacher
// (docs/performance-nn.md): actor 934 -> 256 -> 256 -> 69 and critic 934 -> 256 -> 256 -> 1, 4096
// rows. One iteration is the GEMM sequence of forward + backward: X W for every layer, dW = X^T dY
// for every layer, dX = dY W^T for every layer but the first, row-major as nn::Mlp issues them.
//   BM_UpdateGemms/mode:0  fp32, nn::gemm (oneDNN sgemm)
//   BM_UpdateGemms/mode:1  bf16 operands (already converted), fp32 outputs, nn::gemm_bf16
//   BM_UpdateGemms/mode:2  mode 1 plus converting every operand fp32 -> bf16 first (inputs of
//                          every layer, the three dY, the three weights) as separate passes
//   BM_MlpUpdate           the real Mlp::forward + Mlp::backward(accumulate = false), per precision
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "nn/gemm.hpp"
#include "nn/gemm_bf16.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "nn/tensor.hpp"

namespace {

using mpyr::nn::bf16;
using mpyr::nn::Trans;

constexpr int kBatch = 4096;
const std::vector<std::vector<int>> kNets = {{934, 256, 256, 69}, {934, 256, 256, 1}};

template <class T>
mpyr::nn::AlignedVector<T> filled(size_t count, double scale, uint64_t stream) {
  mpyr::nn::Random random(7, stream);
  mpyr::nn::AlignedVector<T> values(count);
  for (T& v : values) {
    const float f = static_cast<float>(scale * random.normal());
    if constexpr (std::is_same_v<T, float>)
      v = f;
    else
      v = mpyr::nn::float_to_bf16(f);
  }
  return values;
}

void BM_UpdateGemms(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  const auto& sizes = kNets[static_cast<size_t>(state.range(1))];
  const int threads = static_cast<int>(state.range(2));
  const int layers = static_cast<int>(sizes.size()) - 1;
  if (mode > 0 && !mpyr::nn::bf16_gemm_available()) {
    state.SkipWithError("no native bf16 matmul on this machine");
    return;
  }
  mpyr::nn::set_num_threads(threads);
  // Per layer: input x [B, in], weight W [in, out], output / dY [B, out], dW [in, out], dX [B, in].
  std::vector<mpyr::nn::AlignedVector<float>> x, w, y, dy, dw, dx;
  std::vector<mpyr::nn::AlignedVector<bf16>> x16, w16, dy16;
  for (int l = 0; l < layers; ++l) {
    const size_t in = static_cast<size_t>(sizes[static_cast<size_t>(l)]);
    const size_t out = static_cast<size_t>(sizes[static_cast<size_t>(l) + 1]);
    const uint64_t s = static_cast<uint64_t>(l) * 8;
    x.push_back(filled<float>(kBatch * in, 1.0, s));
    w.push_back(filled<float>(in * out, 0.05, s + 1));
    y.emplace_back(kBatch * out);
    dy.push_back(filled<float>(kBatch * out, 0.01, s + 2));
    dw.emplace_back(in * out);
    dx.emplace_back(kBatch * in);
    x16.push_back(filled<bf16>(kBatch * in, 1.0, s));
    w16.push_back(filled<bf16>(in * out, 0.05, s + 1));
    dy16.push_back(filled<bf16>(kBatch * out, 0.01, s + 2));
  }
  auto step = [&] {
    for (int l = 0; l < layers; ++l) {
      const size_t i = static_cast<size_t>(l);
      const int in = sizes[i], out = sizes[i + 1];
      if (mode == 0) {
        mpyr::nn::gemm(Trans::No, Trans::No, kBatch, out, in, 1.0f, x[i].data(), in, w[i].data(),
                       out, 0.0f, y[i].data(), out);
      } else {
        if (mode == 2) {
          mpyr::nn::to_bf16(w[i].data(), w16[i].data(), static_cast<int64_t>(w[i].size()));
          mpyr::nn::to_bf16(x[i].data(), x16[i].data(), static_cast<int64_t>(x[i].size()));
        }
        mpyr::nn::gemm_bf16(Trans::No, Trans::No, kBatch, out, in, x16[i].data(), in, w16[i].data(),
                            out, false, y[i].data(), out);
      }
    }
    for (int l = layers - 1; l >= 0; --l) {
      const size_t i = static_cast<size_t>(l);
      const int in = sizes[i], out = sizes[i + 1];
      if (mode == 0) {
        mpyr::nn::gemm(Trans::Yes, Trans::No, in, out, kBatch, 1.0f, x[i].data(), in, dy[i].data(),
                       out, 0.0f, dw[i].data(), out);
        if (l > 0)
          mpyr::nn::gemm(Trans::No, Trans::Yes, kBatch, in, out, 1.0f, dy[i].data(), out,
                         w[i].data(), out, 0.0f, dx[i].data(), in);
      } else {
        if (mode == 2)
          mpyr::nn::to_bf16(dy[i].data(), dy16[i].data(), static_cast<int64_t>(dy[i].size()));
        mpyr::nn::gemm_bf16(Trans::Yes, Trans::No, in, out, kBatch, x16[i].data(), in,
                            dy16[i].data(), out, false, dw[i].data(), out);
        if (l > 0)
          mpyr::nn::gemm_bf16(Trans::No, Trans::Yes, kBatch, in, out, dy16[i].data(), out,
                              w16[i].data(), out, false, dx[i].data(), in);
      }
    }
  };
  step();  // creates the oneDNN primitives
  for (auto _ : state) {
    step();
    benchmark::ClobberMemory();
  }
  double flops = 0;
  for (int l = 0; l < layers; ++l)
    flops += 2.0 * kBatch * sizes[static_cast<size_t>(l)] * sizes[static_cast<size_t>(l) + 1] *
             (l > 0 ? 3 : 2);
  state.counters["GFLOPS"] =
      benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_sample"] = benchmark::Counter(
      kBatch * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(mode == 0 ? "fp32" : mode == 1 ? "bf16 gemm only" : "bf16 + conversions");
  mpyr::nn::set_num_threads(1);
}

void BM_MlpUpdate(benchmark::State& state) {
  const bool bf16_mode = state.range(0) != 0;
  const auto& sizes = kNets[static_cast<size_t>(state.range(1))];
  mpyr::nn::set_num_threads(static_cast<int>(state.range(2)));
  if (bf16_mode && !mpyr::nn::bf16_gemm_available()) {
    state.SkipWithError("no native bf16 matmul on this machine");
    return;
  }
  mpyr::nn::Mlp<float> mlp({sizes});
  mlp.init(1);
  if (bf16_mode) mlp.set_matmul_precision(mpyr::nn::MatmulPrecision::BF16);
  mlp.reserve(kBatch);
  const auto input = filled<float>(static_cast<size_t>(kBatch) * sizes.front(), 1.0, 1);
  const auto d_output = filled<float>(static_cast<size_t>(kBatch) * sizes.back(), 0.01, 2);
  auto step = [&] {
    benchmark::DoNotOptimize(mlp.forward(input.data(), kBatch));
    mlp.backward(d_output.data(), nullptr, false);
  };
  step();
  for (auto _ : state) {
    step();
    benchmark::ClobberMemory();
  }
  const double flops = mlp.forward_flops(kBatch) + mlp.backward_flops(kBatch, false);
  state.counters["GFLOPS"] =
      benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_sample"] = benchmark::Counter(
      kBatch * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(bf16_mode ? "bf16" : "fp32");
  mpyr::nn::set_num_threads(1);
}

void gemm_arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"mode", "net", "threads"});
  for (int threads : {1, 2})
    for (int net : {0, 1})
      for (int mode : {0, 1, 2}) b->Args({mode, net, threads});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void mlp_arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"bf16", "net", "threads"});
  for (int threads : {1, 2})
    for (int net : {0, 1})
      for (int bf16_mode : {0, 1}) b->Args({bf16_mode, net, threads});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_UpdateGemms)->Apply(gemm_arguments);
BENCHMARK(BM_MlpUpdate)->Apply(mlp_arguments);

}  // namespace
