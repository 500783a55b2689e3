// Steady-state calls of the hot paths (MLP forward/backward, Adam, level pass, normaliser)
// must not allocate: this binary replaces global operator new to count allocations.
// (GEMM backends allocate their own packing buffers with malloc, outside this count.)
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "nn/adam.hpp"
#include "nn/level_pass.hpp"
#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  ++allocations;
  const std::size_t align = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(align, (size + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace mpyr::nn {
namespace {

TEST(NoAllocation, HotPathsAfterWarmUp) {
  Mlp<float> d2({{4 + 6 + 5, 32, 4}}), d1({{4 + 6, 64, 32, 3}});
  d2.init(1);
  d1.init(2);
  Adam<float> adam(static_cast<int64_t>(d1.parameters().size()));
  RunningNormalizer normalizer(6);
  LevelPass pass({{&d2, 4, 5, &normalizer}, {&d1, 4, 0, nullptr}}, 6);
  const int envs = 300;
  pass.reserve(envs);
  std::vector<float> proprio(envs * 6, 0.3f), z2(envs * 4, 0.1f), z1(envs * 4), z0(envs * 3);
  std::vector<float> d_out(envs * 3, 0.5f);
  std::vector<float> input(envs * 10, 0.2f);
  std::vector<int> phase(envs, 1), all(envs), some = {3, 7, 100};
  for (int i = 0; i < envs; ++i) all[static_cast<size_t>(i)] = i;
  const LevelRequest requests[] = {{some, z2.data(), phase.data(), nullptr, z1.data()},
                                   {all, z1.data(), nullptr, nullptr, z0.data()}};
  auto step = [&] {
    normalizer.update(proprio.data(), envs);
    pass.run(proprio.data(), requests);
    d1.forward(input.data(), envs);
    d1.backward(d_out.data(), nullptr, false);
    adam.step(d1.parameters(), d1.gradients(), 1e-3);
  };
  step();  // warm-up sizes every workspace
  const long before = allocations.load();
  for (int i = 0; i < 3; ++i) step();
  EXPECT_EQ(allocations.load() - before, 0);
}

}  // namespace
}  // namespace mpyr::nn
