// Every compiled GEMM backend against a naive double triple loop, over all transpose cases,
// padded leading dimensions and beta values; nn::gemm's row parts against the same loop, and its
// float results bit for bit across thread counts.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "nn/gemm.hpp"
#include "nn/random.hpp"

namespace mpyr::nn {
namespace {

struct Case {
  Trans ta, tb;
  int m, n, k;
  float alpha, beta;
};

double stored(const std::vector<float>& values, Trans trans, int ld, int row, int col) {
  return trans == Trans::Yes ? values[static_cast<size_t>(col * ld + row)]
                             : values[static_cast<size_t>(row * ld + col)];
}

template <class Call>
void check_product(const std::string& what, const Case& c, Call call) {
  Random random(7);
  // Leading dimensions wider than the stored rows exercise the stride arguments.
  const int a_rows = c.ta == Trans::Yes ? c.k : c.m, a_cols = c.ta == Trans::Yes ? c.m : c.k;
  const int b_rows = c.tb == Trans::Yes ? c.n : c.k, b_cols = c.tb == Trans::Yes ? c.k : c.n;
  const int lda = a_cols + 3, ldb = b_cols + 5, ldc = c.n + 2;
  std::vector<float> a(static_cast<size_t>(a_rows * lda)), b(static_cast<size_t>(b_rows * ldb)),
      out(static_cast<size_t>(c.m * ldc));
  for (float& v : a) v = static_cast<float>(random.uniform(-1, 1));
  for (float& v : b) v = static_cast<float>(random.uniform(-1, 1));
  for (float& v : out) v = static_cast<float>(random.uniform(-1, 1));
  const std::vector<float> initial = out;
  call(c, a.data(), lda, b.data(), ldb, out.data(), ldc);
  for (int i = 0; i < c.m; ++i) {
    for (int j = 0; j < c.n; ++j) {
      double expected = 0.0;
      for (int p = 0; p < c.k; ++p)
        expected += stored(a, c.ta, lda, i, p) * stored(b, c.tb, ldb, p, j);
      expected = c.alpha * expected + c.beta * initial[static_cast<size_t>(i * ldc + j)];
      ASSERT_NEAR(out[static_cast<size_t>(i * ldc + j)], expected, 1e-4 * (1.0 + c.k))
          << what << " at (" << i << "," << j << ")";
    }
  }
}

void check_backend(const GemmBackend& backend, const Case& c) {
  check_product(std::string(backend.name), c,
                [&](const Case& cs, const float* a, int lda, const float* b, int ldb, float* out,
                    int ldc) {
                  backend.sgemm(cs.ta, cs.tb, cs.m, cs.n, cs.k, cs.alpha, a, lda, b, ldb, cs.beta,
                                out, ldc);
                });
}

void call_nn_gemm(const Case& c, const float* a, int lda, const float* b, int ldb, float* out,
                  int ldc) {
  gemm(c.ta, c.tb, c.m, c.n, c.k, c.alpha, a, lda, b, ldb, c.beta, out, ldc);
}

TEST(Gemm, EveryBackendMatchesNaiveProduct) {
  const std::vector<Case> cases = {
      {Trans::No, Trans::No, 17, 33, 29, 1.0f, 0.0f},
      {Trans::No, Trans::Yes, 31, 7, 64, 0.5f, 1.0f},
      {Trans::Yes, Trans::No, 9, 40, 13, 1.0f, 1.0f},
      {Trans::Yes, Trans::Yes, 24, 19, 35, 2.0f, 0.5f},
      {Trans::No, Trans::No, 1, 69, 390, 1.0f, 0.0f},
  };
  ASSERT_FALSE(gemm_backends().empty());
  for (const GemmBackend& backend : gemm_backends())
    for (const Case& c : cases) check_backend(backend, c);
}

// Shapes that nn::gemm cuts into several row parts (a short last one included), with strides.
const std::vector<Case> kPartedCases = {
    {Trans::No, Trans::No, 300, 45, 70, 1.0f, 0.0f},
    {Trans::No, Trans::Yes, 517, 33, 20, 0.5f, 1.0f},
    {Trans::Yes, Trans::No, 70, 29, 600, 1.0f, 1.0f},  // a weight gradient: k = batch rows
    {Trans::Yes, Trans::Yes, 129, 17, 40, 2.0f, 0.5f},
    // deeper than one reduction slice (1024): partial products summed in slice order
    {Trans::Yes, Trans::No, 40, 21, 2500, 0.5f, 1.0f},
    {Trans::Yes, Trans::Yes, 37, 9, 1100, 1.0f, 0.0f},
};

TEST(Gemm, RowPartsMatchNaiveProductAtAnyThreadCount) {
  for (int threads : {1, 2, 3}) {
    set_num_threads(threads);
    for (const Case& c : kPartedCases)
      check_product("nn::gemm, " + std::to_string(threads) + " threads", c, call_nn_gemm);
    EXPECT_EQ(omp_get_max_threads(), threads) << "gemm must leave the caller's team size alone";
  }
  set_num_threads(1);
}

// The teacher's update shapes (minibatch 4096, 934 -> 256 -> 256 -> 69): forward, input
// gradient and the deep weight-gradient reductions, bit for bit at 1, 2 and 3 threads.
TEST(Gemm, FloatResultsAreBitIdenticalAcrossThreadCounts) {
  const std::vector<Case> cases = {
      {Trans::No, Trans::No, 4096, 256, 934, 1.0f, 0.0f},
      {Trans::No, Trans::Yes, 4096, 256, 256, 1.0f, 0.0f},
      {Trans::Yes, Trans::No, 934, 256, 4096, 1.0f, 1.0f},
      {Trans::Yes, Trans::No, 256, 69, 4096, 1.0f, 1.0f},
      {Trans::Yes, Trans::No, 256, 1, 4096, 1.0f, 0.0f},  // oneDNN alone: differs at 2 threads
      {Trans::No, Trans::Yes, 256, 256, 4096, 1.0f, 0.0f},  // oneDNN alone: differs at 2 threads
      {Trans::No, Trans::No, 1, 256, 934, 1.0f, 0.0f},
  };
  Random random(11);
  for (const Case& c : cases) {
    const int a_size = c.m * c.k, b_size = c.k * c.n;
    std::vector<float> a(static_cast<size_t>(a_size)), b(static_cast<size_t>(b_size)),
        start(static_cast<size_t>(c.m * c.n));
    for (float& v : a) v = static_cast<float>(random.uniform(-1, 1));
    for (float& v : b) v = static_cast<float>(random.uniform(-1, 1));
    for (float& v : start) v = static_cast<float>(random.uniform(-1, 1));
    const int lda = c.ta == Trans::Yes ? c.m : c.k, ldb = c.tb == Trans::Yes ? c.k : c.n;
    std::vector<std::vector<float>> results;
    for (int threads : {1, 2, 3}) {
      set_num_threads(threads);
      std::vector<float> out = start;
      gemm(c.ta, c.tb, c.m, c.n, c.k, c.alpha, a.data(), lda, b.data(), ldb, c.beta, out.data(),
           c.n);
      results.push_back(std::move(out));
    }
    for (size_t i = 1; i < results.size(); ++i)
      EXPECT_EQ(0, std::memcmp(results[0].data(), results[i].data(), results[0].size() * 4))
          << "m " << c.m << ", n " << c.n << ", k " << c.k << ": thread count changed the bits";
  }
  set_num_threads(1);
}

TEST(Gemm, SlicedReductionWithBetaZeroIgnoresNanInOutput) {
  std::vector<float> a(2000 * 3, 0.5f), b(2000 * 2, 0.25f), out(3 * 2, std::nanf(""));
  gemm(Trans::Yes, Trans::No, 3, 2, 2000, 1.0f, a.data(), 3, b.data(), 2, 0.0f, out.data(), 2);
  for (float v : out) EXPECT_EQ(v, 250.0f);
}

TEST(Gemm, BetaZeroIgnoresNanInOutput) {
  for (const GemmBackend& backend : gemm_backends()) {
    std::vector<float> a(4, 1.0f), b(4, 2.0f), out(4, std::nanf(""));
    backend.sgemm(Trans::No, Trans::No, 2, 2, 2, 1.0f, a.data(), 2, b.data(), 2, 0.0f, out.data(),
                  2);
    for (float v : out) EXPECT_EQ(v, 4.0f) << std::string(backend.name);
  }
}

TEST(Gemm, DoubleReferencePath) {
  const std::vector<double> a = {1, 2, 3, 4, 5, 6};  // 2x3
  const std::vector<double> b = {1, 0, 0, 1, 1, 1};  // 3x2
  std::vector<double> out(4, 0.0);
  gemm(Trans::No, Trans::No, 2, 2, 3, 1.0, a.data(), 3, b.data(), 2, 0.0, out.data(), 2);
  EXPECT_EQ(out, (std::vector<double>{4, 5, 10, 11}));
}

TEST(Gemm, BackendSelection) {
  const std::string original(gemm_backend().name);
  EXPECT_TRUE(set_gemm_backend("eigen"));
  EXPECT_EQ(gemm_backend().name, "eigen");
  EXPECT_FALSE(set_gemm_backend("no-such-backend"));
  EXPECT_TRUE(set_gemm_backend(original));
}

}  // namespace
}  // namespace mpyr::nn
