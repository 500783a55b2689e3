// Running normaliser against a two-pass mean/variance over the same data, merging, clipping.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nn/normalizer.hpp"
#include "nn/random.hpp"

namespace mpyr::nn {
namespace {

constexpr int kDim = 3;

std::vector<float> data(int rows, uint64_t seed) {
  Random random(seed);
  std::vector<float> v(static_cast<size_t>(rows * kDim));
  for (int r = 0; r < rows; ++r) {
    v[static_cast<size_t>(r * kDim)] = static_cast<float>(100.0 + 3.0 * random.normal());
    v[static_cast<size_t>(r * kDim + 1)] = static_cast<float>(-0.01 * random.normal());
    v[static_cast<size_t>(r * kDim + 2)] = static_cast<float>(random.uniform(-7, 1));
  }
  return v;
}

void two_pass(const std::vector<float>& v, std::vector<double>& mean, std::vector<double>& var) {
  const size_t rows = v.size() / kDim;
  mean.assign(kDim, 0.0);
  var.assign(kDim, 0.0);
  for (size_t r = 0; r < rows; ++r)
    for (int d = 0; d < kDim; ++d)
      mean[static_cast<size_t>(d)] += v[r * kDim + static_cast<size_t>(d)];
  for (double& m : mean) m /= static_cast<double>(rows);
  for (size_t r = 0; r < rows; ++r)
    for (int d = 0; d < kDim; ++d) {
      const double e = v[r * kDim + static_cast<size_t>(d)] - mean[static_cast<size_t>(d)];
      var[static_cast<size_t>(d)] += e * e;
    }
  for (double& x : var) x /= static_cast<double>(rows);
}

TEST(RunningNormalizer, UpdatesInChunksMatchTwoPass) {
  const std::vector<float> all = data(1000, 1);
  RunningNormalizer normalizer(kDim);
  // Uneven chunks, including a single row.
  int offset = 0;
  for (int chunk : {1, 17, 300, 682}) {
    normalizer.update(all.data() + offset * kDim, chunk);
    offset += chunk;
  }
  std::vector<double> mean, var;
  two_pass(all, mean, var);
  EXPECT_EQ(normalizer.count(), 1000.0);
  const std::vector<double> got_var = normalizer.variance();
  for (int d = 0; d < kDim; ++d) {
    EXPECT_NEAR(normalizer.mean()[static_cast<size_t>(d)], mean[static_cast<size_t>(d)],
                1e-9 * (1 + std::abs(mean[static_cast<size_t>(d)])));
    EXPECT_NEAR(got_var[static_cast<size_t>(d)], var[static_cast<size_t>(d)],
                1e-9 * var[static_cast<size_t>(d)] + 1e-15);
  }
}

TEST(RunningNormalizer, MergeOfWorkersEqualsOneNormalizerOverAllData) {
  const std::vector<float> a = data(200, 2), b = data(50, 3);
  RunningNormalizer worker_a(kDim), worker_b(kDim), empty(kDim);
  worker_a.update(a.data(), 200);
  worker_b.update(b.data(), 50);
  worker_a.merge(worker_b);
  worker_a.merge(empty);
  std::vector<float> all = a;
  all.insert(all.end(), b.begin(), b.end());
  std::vector<double> mean, var;
  two_pass(all, mean, var);
  const std::vector<double> got_var = worker_a.variance();
  for (int d = 0; d < kDim; ++d) {
    EXPECT_NEAR(worker_a.mean()[static_cast<size_t>(d)], mean[static_cast<size_t>(d)],
                1e-9 * (1 + std::abs(mean[static_cast<size_t>(d)])));
    EXPECT_NEAR(got_var[static_cast<size_t>(d)], var[static_cast<size_t>(d)],
                1e-9 * var[static_cast<size_t>(d)] + 1e-15);
  }
  RunningNormalizer other_dim(kDim + 1);
  EXPECT_THROW(worker_a.merge(other_dim), std::invalid_argument);
}

TEST(RunningNormalizer, NormalizesAndClipsToFive) {
  RunningNormalizer normalizer(1, 0.0);
  const std::vector<float> values = {1, 3};  // mean 2, variance 1
  normalizer.update(values.data(), 2);
  const std::vector<float> in = {2, 3, 2.5f, 100, -100};
  std::vector<float> out(5);
  normalizer.normalize(in.data(), out.data(), 5);
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[1], 1.0f);
  EXPECT_FLOAT_EQ(out[2], 0.5f);
  EXPECT_FLOAT_EQ(out[3], 5.0f);
  EXPECT_FLOAT_EQ(out[4], -5.0f);
}

TEST(RunningNormalizer, EmptyIsIdentityUpToEpsilon) {
  RunningNormalizer normalizer(2);
  const std::vector<float> in = {0.5f, -2.0f};
  std::vector<float> out(2);
  normalizer.normalize(in.data(), out.data(), 1);
  EXPECT_NEAR(out[0], 0.5f, 1e-5);
  EXPECT_NEAR(out[1], -2.0f, 1e-4);
}

}  // namespace
}  // namespace mpyr::nn
