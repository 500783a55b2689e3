// Fused level pass over 4096 environments with the paper's decoder shapes, as the fraction of
// environments at a z3 / z2 boundary varies: the cost should follow the active rows.
// Arguments: percent of envs running D3, percent running D2 (D1 always runs for all).
#include <benchmark/benchmark.h>

#include <vector>

#include "nn/level_pass.hpp"

namespace {

constexpr int kEnvs = 4096, kProprio = 358, kLatent = 32, kAction = 69;

void BM_LevelPass(benchmark::State& state) {
  mpyr::nn::Mlp<float> d3({{kLatent + kProprio + 2, 2048, 1024, 512, kLatent}});
  mpyr::nn::Mlp<float> d2({{kLatent + kProprio + 5, 2048, 1024, 512, kLatent}});
  mpyr::nn::Mlp<float> d1({{kLatent + kProprio, 3096, 2048, 1024, kAction}});
  d3.init(1);
  d2.init(2);
  d1.init(3);
  mpyr::nn::LevelPass pass({{&d3, kLatent, 2}, {&d2, kLatent, 5}, {&d1, kLatent, 0}}, kProprio);
  pass.reserve(kEnvs);
  std::vector<float> proprio(kEnvs * kProprio, 0.1f), z3(kEnvs * kLatent, 0.2f),
      z2(kEnvs * kLatent), z1(kEnvs * kLatent), z0(kEnvs * kAction);
  std::vector<int> phase3(kEnvs, 0), phase2(kEnvs, 0), at_z3, at_z2, all;
  for (int env = 0; env < kEnvs; ++env) {
    if (env * 100 < state.range(0) * kEnvs) at_z3.push_back(env);
    if (env * 100 < state.range(1) * kEnvs) at_z2.push_back(env);
    all.push_back(env);
  }
  const mpyr::nn::LevelRequest requests[] = {
      {at_z3, z3.data(), phase3.data(), nullptr, z2.data()},
      {at_z2, z2.data(), phase2.data(), nullptr, z1.data()},
      {all, z1.data(), nullptr, nullptr, z0.data()},
  };
  for (auto _ : state) {
    pass.run(proprio.data(), requests);
    benchmark::ClobberMemory();
  }
  state.counters["active_rows"] = static_cast<double>(at_z3.size() + at_z2.size() + all.size());
}

BENCHMARK(BM_LevelPass)
    ->ArgNames({"z3_percent", "z2_percent"})
    ->Args({0, 0})
    ->Args({10, 20})
    ->Args({20, 100})
    ->Args({100, 100})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
