// MatmulPrecision::BF16: conversion, gemm_bf16 against fp32 within a derived rounding bound,
// the BF16 Linear and Mlp against the fp32 path, and the determinism nn promises (run to run,
// across thread counts, per row across batch sizes). The fp32 path itself is covered unchanged
// by the other suites; here it is also checked to be unaffected by the option.
//
// The error bound (Higham, Accuracy and Stability of Numerical Algorithms, ch. 3): bf16 keeps 8
// significant bits, so rounding to nearest has unit roundoff u = 2^-8; fp32 has 2^-24. A product
// of two rounded operands is a b (1 + d1)(1 + d2) with |d| <= u, and is exact in fp32 (8 x 8
// bits). Summing K such products in fp32, in any order, adds at most gamma_K = K 2^-24 / (1 -
// K 2^-24) relative to sum |a||b|. The fp32 path has its own gamma_K. Hence, per element,
//   |C_bf16 - C_fp32| <= (2u + u^2 + 2 gamma_K) (|A||B|)_ij,
// about 0.0079 (|A||B|)_ij for K <= 4096. gemm_bf16 and the BF16 Linear are held to exactly
// this; the whole Mlp, where errors travel through several layers, to a network-level figure
// stated at that test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "nn/gemm.hpp"
#include "nn/gemm_bf16.hpp"
#include "nn/linear.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"

namespace mpyr::nn {
namespace {

constexpr double kU = 1.0 / 256.0;  // bf16 unit roundoff, 2^-8

double gamma_fp32(int k) {
  const double ku = k * std::ldexp(1.0, -24);
  return ku / (1.0 - ku);
}
double gemm_tolerance(int k) { return 2 * kU + kU * kU + 2 * gamma_fp32(k); }

std::vector<float> normal_values(size_t count, double scale, uint64_t stream) {
  Random random(11, stream);
  std::vector<float> values(count);
  for (float& v : values) v = static_cast<float>(scale * random.normal());
  return values;
}

std::vector<bf16> rounded(const std::vector<float>& values) {
  std::vector<bf16> result(values.size());
  to_bf16(values.data(), result.data(), static_cast<int64_t>(values.size()));
  return result;
}

bool same_bits(const float* a, const float* b, size_t count) {
  return std::memcmp(a, b, count * sizeof(float)) == 0;
}

// First index where two arrays differ in their bits, or -1.
int64_t first_difference(const float* a, const float* b, int64_t count) {
  for (int64_t i = 0; i < count; ++i)
    if (std::memcmp(a + i, b + i, sizeof(float)) != 0) return i;
  return -1;
}

class Bf16 : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!bf16_gemm_available()) GTEST_SKIP() << "no native bf16 matmul on this CPU or build";
  }
  void TearDown() override { set_num_threads(1); }
};
// One suite per layer, so that ctest -R "Gemm|Linear|Mlp" selects them with the fp32 ones.
class GemmBf16 : public Bf16 {};
class LinearBf16 : public Bf16 {};
class MlpBf16 : public Bf16 {};

TEST(GemmBf16Conversion, ArrayConversionMatchesScalarRoundToNearestEven) {
  std::vector<float> values = normal_values(1000, 3.0, 1);
  const float specials[] = {0.0f,
                            -0.0f,
                            1.0f,
                            -1.0f,
                            1.00390625f,             // 1 + 2^-8: a tie, rounds to even (1)
                            1.01171875f,             // 1 + 3 * 2^-8: a tie, rounds up to 1 + 2^-6
                            std::ldexp(1.0f, -130),  // denormal: flushed to zero
                            -std::ldexp(1.0f, -140),
                            std::numeric_limits<float>::max(),  // rounds up to infinity
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::min()};
  values.insert(values.begin(), std::begin(specials), std::end(specials));
  for (size_t count : {size_t(1), size_t(15), size_t(16), size_t(17), values.size()}) {
    std::vector<bf16> converted(count);
    to_bf16(values.data(), converted.data(), static_cast<int64_t>(count));
    for (size_t i = 0; i < count; ++i)
      ASSERT_EQ(converted[i], float_to_bf16(values[i])) << "element " << i << " of " << count;
  }
  EXPECT_EQ(float_to_bf16(1.00390625f), 0x3f80);
  EXPECT_EQ(float_to_bf16(1.01171875f), 0x3f82);
  EXPECT_EQ(float_to_bf16(std::ldexp(1.0f, -130)), 0x0000);
  EXPECT_EQ(float_to_bf16(-std::ldexp(1.0f, -140)), 0x8000);
  EXPECT_EQ(float_to_bf16(std::numeric_limits<float>::max()), 0x7f80);
  EXPECT_TRUE(std::isnan(bf16_to_float(float_to_bf16(std::numeric_limits<float>::quiet_NaN()))));
  for (size_t i = 13; i < values.size(); ++i) {
    const double x = values[i];
    EXPECT_LE(std::abs(bf16_to_float(float_to_bf16(values[i])) - x), kU * std::abs(x));
  }
}

// Every transpose case, strides wider than the matrices, overwrite and accumulate, reductions
// from 1 to 4096 (the minibatch), and row counts that exercise the padded small parts.
TEST_F(GemmBf16, IsWithinTheRoundingBoundOfFp32) {
  struct Case {
    Trans ta, tb;
    int m, n, k;
  };
  const Case cases[] = {
      {Trans::No, Trans::No, 300, 256, 934}, {Trans::No, Trans::No, 77, 69, 256},
      {Trans::No, Trans::No, 5, 1, 256},     {Trans::Yes, Trans::No, 300, 69, 4096},
      {Trans::Yes, Trans::No, 256, 1, 1000}, {Trans::No, Trans::Yes, 1100, 256, 69},
      {Trans::No, Trans::Yes, 3, 934, 256},  {Trans::Yes, Trans::Yes, 40, 50, 60},
      {Trans::No, Trans::No, 9, 7, 1},
  };
  for (const Case& c : cases) {
    const int a_rows = c.ta == Trans::Yes ? c.k : c.m, a_cols = c.ta == Trans::Yes ? c.m : c.k;
    const int b_rows = c.tb == Trans::Yes ? c.n : c.k, b_cols = c.tb == Trans::Yes ? c.k : c.n;
    const int lda = a_cols + 3, ldb = b_cols + 5, ldc = c.n + 2;
    const auto a = normal_values(static_cast<size_t>(a_rows) * lda, 1.0, 2);
    const auto b = normal_values(static_cast<size_t>(b_rows) * ldb, 0.1, 3);
    const auto c0 = normal_values(static_cast<size_t>(c.m) * ldc, 1.0, 4);
    const auto a16 = rounded(a), b16 = rounded(b);
    std::vector<double> magnitude(static_cast<size_t>(c.m) * c.n, 0.0);  // (|A||B|)_ij
    for (int i = 0; i < c.m; ++i)
      for (int kk = 0; kk < c.k; ++kk) {
        const double av = std::abs(c.ta == Trans::Yes ? a[static_cast<size_t>(kk) * lda + i]
                                                      : a[static_cast<size_t>(i) * lda + kk]);
        for (int j = 0; j < c.n; ++j)
          magnitude[static_cast<size_t>(i) * c.n + j] +=
              av * std::abs(c.tb == Trans::Yes ? b[static_cast<size_t>(j) * ldb + kk]
                                               : b[static_cast<size_t>(kk) * ldb + j]);
      }
    for (int threads : {1, 2}) {
      set_num_threads(threads);
      for (bool accumulate : {false, true}) {
        std::vector<float> c16 = c0, c32 = c0;
        gemm_bf16(c.ta, c.tb, c.m, c.n, c.k, a16.data(), lda, b16.data(), ldb, accumulate,
                  c16.data(), ldc);
        gemm(c.ta, c.tb, c.m, c.n, c.k, 1.0f, a.data(), lda, b.data(), ldb,
             accumulate ? 1.0f : 0.0f, c32.data(), ldc);
        // The accumulated C is one more fp32 term of the sum.
        const double tolerance = gemm_tolerance(c.k + 1);
        for (int i = 0; i < c.m; ++i) {
          for (int j = 0; j < c.n; ++j) {
            const size_t at = static_cast<size_t>(i) * ldc + j;
            const double bound = tolerance * (magnitude[static_cast<size_t>(i) * c.n + j] +
                                              (accumulate ? std::abs(c0[at]) : 0.0));
            ASSERT_LE(std::abs(static_cast<double>(c16[at]) - c32[at]), bound)
                << "m " << c.m << " n " << c.n << " k " << c.k << " at (" << i << ", " << j
                << "), accumulate " << accumulate << ", threads " << threads;
          }
        }
        // Padding columns of C are never written.
        for (int i = 0; i < c.m; ++i)
          for (int j = c.n; j < ldc; ++j)
            ASSERT_EQ(c16[static_cast<size_t>(i) * ldc + j], c0[static_cast<size_t>(i) * ldc + j]);
      }
    }
  }
}

// Row independence and thread-count independence at the GEMM level, including deep reductions
// (k = 3096, 4096) where oneDNN's own result would depend on the row count, and the widths 1
// and 69 where it switches kernels for a few rows.
TEST_F(GemmBf16, RowsDependOnlyOnTheirInputsForAnyBatchAndThreads) {
  struct Case {
    Trans tb;
    int n, k;
  };
  for (const Case c :
       {Case{Trans::No, 256, 3096}, Case{Trans::No, 69, 934}, Case{Trans::No, 1, 4096},
        Case{Trans::Yes, 256, 2048}, Case{Trans::Yes, 934, 69}}) {
    const int m = 1500;
    const int ldb = c.tb == Trans::Yes ? c.k : c.n;
    const auto a = rounded(normal_values(static_cast<size_t>(m) * c.k, 1.0, 20));
    const auto b = rounded(normal_values(static_cast<size_t>(c.k) * c.n, 0.05, 21));
    std::vector<float> full(static_cast<size_t>(m) * c.n);
    set_num_threads(1);
    gemm_bf16(Trans::No, c.tb, m, c.n, c.k, a.data(), c.k, b.data(), ldb, false, full.data(), c.n);
    for (int threads : {1, 2}) {
      set_num_threads(threads);
      struct Slice {
        int begin, rows;
      };
      for (const Slice s : {Slice{0, m}, Slice{0, 1}, Slice{1499, 1}, Slice{10, 2}, Slice{33, 31},
                            Slice{100, 33}, Slice{7, 480}, Slice{250, 1025}}) {
        std::vector<float> part(static_cast<size_t>(s.rows) * c.n);
        gemm_bf16(Trans::No, c.tb, s.rows, c.n, c.k, a.data() + static_cast<int64_t>(s.begin) * c.k,
                  c.k, b.data(), ldb, false, part.data(), c.n);
        EXPECT_EQ(first_difference(part.data(), full.data() + static_cast<int64_t>(s.begin) * c.n,
                                   static_cast<int64_t>(part.size())),
                  -1)
            << "n " << c.n << " k " << c.k << " rows [" << s.begin << ", +" << s.rows
            << "), threads " << threads;
      }
    }
  }
  // The weight-gradient form dW = X^T dY, reduction over a batch of 4096.
  for (const int n : {1, 69, 256}) {
    const int rows = 934, k = 4096;
    const auto x = rounded(normal_values(static_cast<size_t>(k) * rows, 1.0, 22));
    const auto dy = rounded(normal_values(static_cast<size_t>(k) * n, 0.01, 23));
    std::vector<float> one(static_cast<size_t>(rows) * n), two(one.size());
    set_num_threads(1);
    gemm_bf16(Trans::Yes, Trans::No, rows, n, k, x.data(), rows, dy.data(), n, false, one.data(),
              n);
    set_num_threads(2);
    gemm_bf16(Trans::Yes, Trans::No, rows, n, k, x.data(), rows, dy.data(), n, false, two.data(),
              n);
    EXPECT_EQ(first_difference(one.data(), two.data(), static_cast<int64_t>(one.size())), -1)
        << "dW with n " << n;
  }
}

// One Linear, both directions, fed the same fp32 pre-activations so that d(pre) is the same
// fp32 array in both paths: the bias gradient must then be bit-identical and dW, dx within the
// GEMM bound; the forward pre-activation within the bound plus the bias (an exact common term).
TEST_F(LinearBf16, ForwardAndBackwardAreWithinTheRoundingBound) {
  const int batch = 333, in = 934, out = 256;
  const auto x = normal_values(static_cast<size_t>(batch) * in, 1.0, 5);
  const auto weight = normal_values(static_cast<size_t>(in) * out, 1.0 / std::sqrt(in), 6);
  const auto bias = normal_values(out, 0.1, 7);
  const auto d_post = normal_values(static_cast<size_t>(batch) * out, 0.01, 8);
  const auto x16 = rounded(x), w16 = rounded(weight);
  std::vector<float> pre32(static_cast<size_t>(batch) * out), post32(pre32.size());
  std::vector<float> pre16(pre32.size()), post16(pre32.size());
  std::vector<bf16> next16(pre32.size());
  linear_forward(x.data(), weight.data(), bias.data(), batch, in, out, Activation::SiLU,
                 pre32.data(), post32.data());
  linear_forward_bf16(x16.data(), w16.data(), bias.data(), batch, in, out, Activation::SiLU,
                      pre16.data(), post16.data(), next16.data());
  const double tolerance = gemm_tolerance(in + 1);
  for (int r = 0; r < batch; ++r) {
    for (int c = 0; c < out; ++c) {
      double magnitude = std::abs(bias[static_cast<size_t>(c)]);
      for (int k = 0; k < in; ++k)
        magnitude += std::abs(static_cast<double>(x[static_cast<size_t>(r) * in + k]) *
                              weight[static_cast<size_t>(k) * out + c]);
      const size_t at = static_cast<size_t>(r) * out + c;
      ASSERT_LE(std::abs(static_cast<double>(pre16[at]) - pre32[at]), tolerance * magnitude);
      ASSERT_EQ(next16[at], float_to_bf16(post16[at]));
    }
  }

  std::vector<float> d32 = d_post, d16 = d_post;
  std::vector<bf16> d_pre16(d_post.size());
  std::vector<float> dw32(weight.size(), 0.5f), dw16(weight.size(), 0.5f);
  std::vector<float> db32(out, 0.25f), db16(out, 0.25f);
  std::vector<float> dx32(x.size()), dx16(x.size());
  linear_backward(x.data(), weight.data(), pre32.data(), post32.data(), batch, in, out,
                  Activation::SiLU, d32.data(), dw32.data(), db32.data(), dx32.data(), true);
  linear_backward_bf16(x16.data(), w16.data(), pre32.data(), post32.data(), batch, in, out,
                       Activation::SiLU, d16.data(), d_pre16.data(), dw16.data(), db16.data(),
                       dx16.data(), true);
  ASSERT_TRUE(same_bits(d32.data(), d16.data(), d32.size())) << "d(pre) is computed in fp32";
  ASSERT_TRUE(same_bits(db32.data(), db16.data(), db32.size()));
  const std::vector<float>& d_pre = d32;
  const double dw_tolerance = gemm_tolerance(batch + 1);
  for (int i = 0; i < in; ++i) {
    for (int c = 0; c < out; ++c) {
      double magnitude = 0.5;
      for (int r = 0; r < batch; ++r)
        magnitude += std::abs(static_cast<double>(x[static_cast<size_t>(r) * in + i]) *
                              d_pre[static_cast<size_t>(r) * out + c]);
      const size_t at = static_cast<size_t>(i) * out + c;
      ASSERT_LE(std::abs(static_cast<double>(dw16[at]) - dw32[at]), dw_tolerance * magnitude);
    }
  }
  const double dx_tolerance = gemm_tolerance(out);
  for (int r = 0; r < batch; ++r) {
    for (int i = 0; i < in; ++i) {
      double magnitude = 0;
      for (int c = 0; c < out; ++c)
        magnitude += std::abs(static_cast<double>(d_pre[static_cast<size_t>(r) * out + c]) *
                              weight[static_cast<size_t>(i) * out + c]);
      const size_t at = static_cast<size_t>(r) * in + i;
      ASSERT_LE(std::abs(static_cast<double>(dx16[at]) - dx32[at]), dx_tolerance * magnitude);
    }
  }
}

// The teacher's networks: actor 934 -> 256 -> 256 -> 69 and critic 934 -> 256 -> 256 -> 1.
const std::vector<int> kActor = {934, 256, 256, 69};
const std::vector<int> kCritic = {934, 256, 256, 1};

struct Pass {
  std::vector<float> output, gradients, d_input;
};

Pass run(Mlp<float>& mlp, const std::vector<float>& input, const std::vector<float>& d_output,
         int batch) {
  Pass pass;
  const float* out = mlp.forward(input.data(), batch);
  pass.output.assign(out, out + static_cast<size_t>(batch) * mlp.output_size());
  pass.d_input.resize(static_cast<size_t>(batch) * mlp.input_size());
  mlp.backward(d_output.data(), pass.d_input.data(), false);
  pass.gradients.assign(mlp.gradients().begin(), mlp.gradients().end());
  return pass;
}

double relative_error(const std::vector<float>& value, const std::vector<float>& reference) {
  double diff = 0, norm = 0;
  for (size_t i = 0; i < value.size(); ++i) {
    diff += (static_cast<double>(value[i]) - reference[i]) * (value[i] - reference[i]);
    norm += static_cast<double>(reference[i]) * reference[i];
  }
  return std::sqrt(diff / norm);
}

// Network level. Each GEMM's result is off by at most (2u + ...) |A||B| per element (above); with
// independent rounding errors a dot product's error is about u sqrt(2/3) times the root of the
// sum of its squared terms, so a GEMM has a relative (Frobenius) error of order u. Errors reach
// the output through the 3 forward GEMMs and a first-layer weight gradient through 6 (3 forward,
// 2 dx, 1 dW), each at most adding its own: the bound is 4u per GEMM on the path (a factor 4 for
// the layers' gains), 3 * 4u = 0.047 for outputs, 6 * 4u = 0.094 for gradients and d_input. The
// error must also be clearly non-zero (above u / 8), or the test is not exercising bf16.
TEST_F(MlpBf16, MatchesFp32WithinThePropagatedBound) {
  for (const auto& sizes : {kActor, kCritic}) {
    const int batch = 512;
    Mlp<float> fp32({sizes}), reduced({sizes});
    fp32.init(3);
    reduced.init(3);
    reduced.set_matmul_precision(MatmulPrecision::BF16);
    EXPECT_EQ(reduced.matmul_precision(), MatmulPrecision::BF16);
    const auto input = normal_values(static_cast<size_t>(batch) * sizes.front(), 1.0, 9);
    const auto d_output = normal_values(static_cast<size_t>(batch) * sizes.back(), 0.01, 10);
    const Pass want = run(fp32, input, d_output, batch);
    const Pass got = run(reduced, input, d_output, batch);
    const double output_error = relative_error(got.output, want.output);
    EXPECT_LT(output_error, 3 * 4 * kU);
    EXPECT_GT(output_error, kU / 8);
    EXPECT_LT(relative_error(got.d_input, want.d_input), 6 * 4 * kU);
    for (int layer = 0; layer < fp32.num_layers(); ++layer) {
      const size_t count = static_cast<size_t>(fp32.layer_in(layer)) * fp32.layer_out(layer);
      const float* w32 = fp32.weight_grad(layer);
      const float* w16 = reduced.weight_grad(layer);
      EXPECT_LT(relative_error(std::vector<float>(w16, w16 + count),
                               std::vector<float>(w32, w32 + count)),
                6 * 4 * kU)
          << "weight gradient of layer " << layer;
      const float* b32 = fp32.bias_grad(layer);
      const float* b16 = reduced.bias_grad(layer);
      const size_t bias_count = static_cast<size_t>(fp32.layer_out(layer));
      EXPECT_LT(relative_error(std::vector<float>(b16, b16 + bias_count),
                               std::vector<float>(b32, b32 + bias_count)),
                6 * 4 * kU)
          << "bias gradient of layer " << layer;
    }
    // Parameters are untouched fp32 master weights.
    EXPECT_TRUE(
        same_bits(fp32.parameters().data(), reduced.parameters().data(), fp32.parameters().size()));
  }
}

TEST_F(MlpBf16, RunToRunAndAcrossThreadCountsBitIdentical) {
  for (const auto& sizes : {kActor, kCritic}) {
    const int batch = 4096;
    const auto input = normal_values(static_cast<size_t>(batch) * sizes.front(), 1.0, 12);
    const auto d_output = normal_values(static_cast<size_t>(batch) * sizes.back(), 0.01, 13);
    std::vector<Pass> passes;
    for (int threads : {1, 1, 2, 2}) {
      set_num_threads(threads);
      Mlp<float> mlp({sizes});
      mlp.init(4);
      mlp.set_matmul_precision(MatmulPrecision::BF16);
      passes.push_back(run(mlp, input, d_output, batch));
      // infer gives the forward's outputs.
      const float* inferred = mlp.infer(input.data(), batch);
      ASSERT_TRUE(same_bits(inferred, passes.back().output.data(), passes.back().output.size()));
    }
    for (size_t i = 1; i < passes.size(); ++i) {
      EXPECT_EQ(first_difference(passes[i].output.data(), passes[0].output.data(),
                                 static_cast<int64_t>(passes[0].output.size())),
                -1)
          << "outputs, pass " << i;
      EXPECT_EQ(first_difference(passes[i].gradients.data(), passes[0].gradients.data(),
                                 static_cast<int64_t>(passes[0].gradients.size())),
                -1)
          << "gradients, pass " << i;
      EXPECT_EQ(first_difference(passes[i].d_input.data(), passes[0].d_input.data(),
                                 static_cast<int64_t>(passes[0].d_input.size())),
                -1)
          << "input gradients, pass " << i;
    }
  }
}

// A row's output (forward and infer) and its input gradient must not depend on the batch it is
// evaluated in: batches of 4096 and of 512 at any offset, down to single rows, where oneDNN
// would pick another kernel for the critic's width-1 output without the padding.
TEST_F(MlpBf16, EachRowIsIndependentOfItsBatch) {
  for (const auto& sizes : {kActor, kCritic}) {
    const int batch = 4096, in = sizes.front(), out = sizes.back();
    const auto input = normal_values(static_cast<size_t>(batch) * in, 1.0, 14);
    const auto d_output = normal_values(static_cast<size_t>(batch) * out, 0.01, 15);
    for (int threads : {1, 2}) {
      set_num_threads(threads);
      Mlp<float> mlp({sizes});
      mlp.init(5);
      mlp.set_matmul_precision(MatmulPrecision::BF16);
      const Pass full = run(mlp, input, d_output, batch);
      struct Slice {
        int begin, rows;
      };
      for (const Slice s : {Slice{0, 512}, Slice{1000, 512}, Slice{3584, 512}, Slice{4095, 1},
                            Slice{7, 1}, Slice{100, 3}, Slice{200, 17}, Slice{300, 33},
                            Slice{555, 100}, Slice{1, 1100}, Slice{1, 4095}}) {
        const std::vector<float> sub_input(
            input.begin() + static_cast<int64_t>(s.begin) * in,
            input.begin() + static_cast<int64_t>(s.begin + s.rows) * in);
        const std::vector<float> sub_d(
            d_output.begin() + static_cast<int64_t>(s.begin) * out,
            d_output.begin() + static_cast<int64_t>(s.begin + s.rows) * out);
        const Pass part = run(mlp, sub_input, sub_d, s.rows);
        EXPECT_EQ(first_difference(part.output.data(),
                                   full.output.data() + static_cast<int64_t>(s.begin) * out,
                                   static_cast<int64_t>(s.rows) * out),
                  -1)
            << "output rows [" << s.begin << ", +" << s.rows << "), threads " << threads;
        EXPECT_EQ(first_difference(part.d_input.data(),
                                   full.d_input.data() + static_cast<int64_t>(s.begin) * in,
                                   static_cast<int64_t>(s.rows) * in),
                  -1)
            << "input-gradient rows [" << s.begin << ", +" << s.rows << "), threads " << threads;
        const float* inferred = mlp.infer(sub_input.data(), s.rows);
        EXPECT_EQ(
            first_difference(inferred, full.output.data() + static_cast<int64_t>(s.begin) * out,
                             static_cast<int64_t>(s.rows) * out),
            -1)
            << "inferred rows [" << s.begin << ", +" << s.rows << "), threads " << threads;
      }
    }
  }
}

// The option off is today's fp32 path: a network switched to BF16 and back gives the same bits
// as one never switched, and both equal the plain linear_forward / linear_backward chain.
TEST(MlpBf16Option, OffIsTheFp32PathBitForBit) {
  const std::vector<int> sizes = {37, 64, 48, 5};
  const int batch = 300;
  Mlp<float> plain({sizes}), toggled({sizes});
  plain.init(6);
  toggled.init(6);
  EXPECT_EQ(plain.matmul_precision(), MatmulPrecision::F32);
  const auto input = normal_values(static_cast<size_t>(batch) * sizes.front(), 1.0, 16);
  const auto d_output = normal_values(static_cast<size_t>(batch) * sizes.back(), 0.1, 17);
  if (bf16_gemm_available()) {
    toggled.set_matmul_precision(MatmulPrecision::BF16);
    run(toggled, input, d_output, batch);
  }
  toggled.set_matmul_precision(MatmulPrecision::F32);
  const Pass a = run(plain, input, d_output, batch);
  const Pass b = run(toggled, input, d_output, batch);
  EXPECT_TRUE(same_bits(a.output.data(), b.output.data(), a.output.size()));
  EXPECT_TRUE(same_bits(a.gradients.data(), b.gradients.data(), a.gradients.size()));
  EXPECT_TRUE(same_bits(a.d_input.data(), b.d_input.data(), a.d_input.size()));

  // The same network by hand, layer by layer, with the fp32 kernels.
  std::vector<std::vector<float>> pre(3), post(3);
  const float* x = input.data();
  for (int l = 0; l < 3; ++l) {
    const Activation act = l == 2 ? Activation::Identity : Activation::SiLU;
    pre[static_cast<size_t>(l)].resize(static_cast<size_t>(batch) *
                                       sizes[static_cast<size_t>(l) + 1]);
    post[static_cast<size_t>(l)].resize(pre[static_cast<size_t>(l)].size());
    linear_forward(x, plain.weight(l), plain.bias(l), batch, sizes[static_cast<size_t>(l)],
                   sizes[static_cast<size_t>(l) + 1], act, pre[static_cast<size_t>(l)].data(),
                   post[static_cast<size_t>(l)].data());
    x = post[static_cast<size_t>(l)].data();
  }
  EXPECT_TRUE(same_bits(x, a.output.data(), a.output.size()));
  std::vector<float> grads(plain.gradients().size(), 0.0f), d = d_output, d_next, d_input;
  for (int l = 2; l >= 0; --l) {
    const size_t i = static_cast<size_t>(l);
    const Activation act = l == 2 ? Activation::Identity : Activation::SiLU;
    const float* layer_x = l == 0 ? input.data() : post[i - 1].data();
    d_next.assign(static_cast<size_t>(batch) * sizes[i], 0.0f);
    const int64_t w_offset = plain.weight(l) - plain.parameters().data();
    const int64_t b_offset = plain.bias(l) - plain.parameters().data();
    linear_backward(layer_x, plain.weight(l), pre[i].data(), post[i].data(), batch, sizes[i],
                    sizes[i + 1], act, d.data(), grads.data() + w_offset, grads.data() + b_offset,
                    d_next.data(), false);
    d.swap(d_next);
  }
  EXPECT_TRUE(same_bits(d.data(), a.d_input.data(), a.d_input.size()));
  EXPECT_TRUE(same_bits(grads.data(), a.gradients.data(), grads.size()));
}

TEST(MlpBf16Option, DoubleNetworksRefuseBf16) {
  Mlp<double> mlp({{4, 3}});
  EXPECT_THROW(mlp.set_matmul_precision(MatmulPrecision::BF16), std::invalid_argument);
  mlp.set_matmul_precision(MatmulPrecision::F32);
  EXPECT_EQ(mlp.matmul_precision(), MatmulPrecision::F32);
}

}  // namespace
}  // namespace mpyr::nn
