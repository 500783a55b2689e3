// MSE and AR(1) smoothness: values by hand, gradients by finite differences in double.
#include <gtest/gtest.h>

#include <vector>

#include "nn/mse.hpp"
#include "nn/random.hpp"
#include "nn/smoothness.hpp"
#include "tests/nn/gradcheck.hpp"

namespace mpyr::nn {
namespace {

std::vector<double> random_vector(size_t size, uint64_t seed) {
  Random random(seed);
  std::vector<double> v(size);
  for (double& x : v) x = random.uniform(-1, 1);
  return v;
}

TEST(Mse, ValueByHand) {
  const std::vector<double> prediction = {1, 2, 3, 4}, target = {0, 2, 5, 4};
  // (1 + 0 + 4 + 0) / 4
  EXPECT_DOUBLE_EQ(mse_loss(prediction.data(), target.data(), 4), 1.25);
}

TEST(Mse, GradientMatchesFiniteDifferences) {
  std::vector<double> prediction = random_vector(12, 1), target = random_vector(12, 2);
  std::vector<double> grad(12, 0.0);
  mse_loss(prediction.data(), target.data(), 12, grad.data(), 0.7);
  test::expect_gradient(
      prediction.data(), grad.data(), 12,
      [&] { return 0.7 * mse_loss(prediction.data(), target.data(), 12); }, "mse d_prediction");
}

TEST(Ar1Smoothness, ValueByHand) {
  // Two steps, one row, dim 2: z0 = (1, 2), z1 = (1, 0); residual = z1 - 0.5 z0 = (0.5, -1).
  const std::vector<double> z = {1, 2, 1, 0};
  EXPECT_DOUBLE_EQ(ar1_smoothness(z.data(), 2, 1, 2, 0.5), 1.25);
  // Constant sequence with phi = 1 costs nothing.
  const std::vector<double> flat = {3, 3, 3, 3, 3, 3};
  EXPECT_DOUBLE_EQ(ar1_smoothness(flat.data(), 3, 1, 2, 1.0), 0.0);
}

TEST(Ar1Smoothness, GradientMatchesFiniteDifferences) {
  const int steps = 4, rows = 3, dim = 5;
  std::vector<double> z = random_vector(steps * rows * dim, 3);
  std::vector<double> grad(z.size(), 0.0);
  ar1_smoothness(z.data(), steps, rows, dim, 0.99, grad.data(), 0.005);
  test::expect_gradient(
      z.data(), grad.data(), static_cast<int>(z.size()),
      [&] { return 0.005 * ar1_smoothness(z.data(), steps, rows, dim, 0.99); }, "ar1 d_z");
}

}  // namespace
}  // namespace mpyr::nn
