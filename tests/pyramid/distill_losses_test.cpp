// The loss terms of level distillation in double: reconstruction (unsquared L2) and masked AR(1)
// gradients against central finite differences, the AR(1) mask at episode starts against a
// hand-computed value, the KL against its closed form on hand-made Gaussians, and the Gaussian
// head's clamp and its gradient.
#include "pyramid/distill_losses.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "nn/gaussian.hpp"
#include "nn/random.hpp"
#include "pyramid/latent_level.hpp"

namespace mpyr::pyramid {
namespace {

std::vector<double> random_values(int count, uint64_t seed, double scale = 1.0) {
  nn::Random random(seed);
  std::vector<double> values(static_cast<size_t>(count));
  for (double& v : values) v = scale * random.normal();
  return values;
}

// Central differences of f at x, compared entry by entry with the analytic gradient.
void expect_gradient(const std::function<double(const std::vector<double>&)>& f,
                     std::vector<double> x, const std::vector<double>& analytic, double tolerance) {
  const double h = 1e-6;
  for (size_t i = 0; i < x.size(); ++i) {
    const double saved = x[i];
    x[i] = saved + h;
    const double up = f(x);
    x[i] = saved - h;
    const double down = f(x);
    x[i] = saved;
    EXPECT_NEAR(analytic[i], (up - down) / (2 * h), tolerance) << "entry " << i;
  }
}

TEST(ReconstructionL2, GradientMatchesFiniteDifferences) {
  const int rows = 5, dim = 7;
  const std::vector<double> x = random_values(rows * dim, 1), target = random_values(rows * dim, 2);
  std::vector<double> grad(x.size(), 0.0);
  const double scale = 0.7;
  const double value =
      reconstruction_l2<double>(x.data(), target.data(), rows, dim, grad.data(), scale);
  const auto f = [&](const std::vector<double>& v) {
    return scale * reconstruction_l2<double>(v.data(), target.data(), rows, dim, nullptr);
  };
  EXPECT_NEAR(scale * value, f(x), 1e-12);
  expect_gradient(f, x, grad, 1e-7);
}

TEST(ReconstructionL2, IsTheMeanUnsquaredRowNorm) {
  // rows (3, 4) and (0, 0) against zero: norms 5 and 0, mean 2.5; the zero row has no gradient
  const std::vector<double> x = {3, 4, 0, 0}, target = {0, 0, 0, 0};
  std::vector<double> grad(4, 0.0);
  EXPECT_DOUBLE_EQ(reconstruction_l2<double>(x.data(), target.data(), 2, 2, grad.data()), 2.5);
  EXPECT_DOUBLE_EQ(grad[0], 0.5 * 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(grad[1], 0.5 * 4.0 / 5.0);
  EXPECT_EQ(grad[2], 0.0);
  EXPECT_EQ(grad[3], 0.0);
}

TEST(Ar1MaskedL2, GradientMatchesFiniteDifferences) {
  const int rows = 8, dim = 4;
  const std::vector<double> mean = random_values(rows * dim, 3);
  // two envs of 4 steps: rows 0-3 and 4-7, an episode start at row 2
  const std::vector<unsigned char> continues = {0, 1, 0, 1, 0, 1, 1, 1};
  std::vector<double> grad(mean.size(), 0.0);
  const double phi = 0.99, weight = 0.005;
  ar1_masked_l2<double>(mean.data(), continues.data(), rows, dim, phi, grad.data(), weight);
  const auto f = [&](const std::vector<double>& v) {
    return weight * ar1_masked_l2<double>(v.data(), continues.data(), rows, dim, phi, nullptr);
  };
  expect_gradient(f, mean, grad, 1e-9);
}

TEST(Ar1MaskedL2, PairsAcrossEpisodeStartsAreMasked) {
  // 1-d means 1, 2, 10, 11 with an episode start at row 2: pairs (0,1) and (2,3) only,
  // |2 - 0.5 * 1| = 1.5 and |11 - 0.5 * 10| = 6, mean 3.75; the jump 2 -> 10 is not a pair
  const std::vector<double> mean = {1, 2, 10, 11};
  const std::vector<unsigned char> continues = {1, 1, 0, 1};  // continues[0] is ignored
  std::vector<double> grad(4, 0.0);
  EXPECT_DOUBLE_EQ(ar1_masked_l2<double>(mean.data(), continues.data(), 4, 1, 0.5, grad.data()),
                   3.75);
  // d/dmu: pair (0,1) gives row1 +0.5, row0 -0.25; pair (2,3) gives row3 +0.5, row2 -0.25
  EXPECT_DOUBLE_EQ(grad[0], -0.25);
  EXPECT_DOUBLE_EQ(grad[1], 0.5);
  EXPECT_DOUBLE_EQ(grad[2], -0.25);
  EXPECT_DOUBLE_EQ(grad[3], 0.5);
  const std::vector<unsigned char> none = {1, 0, 0, 0};
  EXPECT_EQ(ar1_masked_l2<double>(mean.data(), none.data(), 4, 1, 0.5, nullptr), 0.0);
}

TEST(GaussianKl, MatchesTheClosedFormOnHandMadeGaussians) {
  // q = N(1, 0.5^2), p = N(0, 2^2) per dimension, two dimensions, the second with q = p:
  // KL = log(2 / 0.5) + (0.25 + 1) / (2 * 4) - 0.5 = log 4 + 0.15625 - 0.5 per the first
  const double q_mean[2] = {1.0, 0.3}, q_log_std[2] = {std::log(0.5), std::log(1.5)};
  const double p_mean[2] = {0.0, 0.3}, p_log_std[2] = {std::log(2.0), std::log(1.5)};
  const nn::DiagGaussian<double> q{q_mean, q_log_std, false, 1, 2},
      p{p_mean, p_log_std, false, 1, 2};
  double kl = 0.0;
  nn::gaussian_kl(q, p, &kl);
  EXPECT_NEAR(kl, std::log(4.0) + 0.15625 - 0.5, 1e-14);
}

TEST(GaussianKl, GradientMatchesFiniteDifferences) {
  const int rows = 3, dim = 4;
  // parameters: q mean, q log-std, p mean, p log-std
  std::vector<double> x = random_values(4 * rows * dim, 4, 0.5);
  const int n = rows * dim;
  const auto kl_sum = [&](const std::vector<double>& v) {
    const nn::DiagGaussian<double> q{v.data(), v.data() + n, false, rows, dim};
    const nn::DiagGaussian<double> p{v.data() + 2 * n, v.data() + 3 * n, false, rows, dim};
    std::vector<double> kl(rows);
    nn::gaussian_kl(q, p, kl.data());
    return kl[0] + kl[1] + kl[2];
  };
  std::vector<double> grad(x.size(), 0.0);
  const nn::DiagGaussian<double> q{x.data(), x.data() + n, false, rows, dim};
  const nn::DiagGaussian<double> p{x.data() + 2 * n, x.data() + 3 * n, false, rows, dim};
  const std::vector<double> ones(rows, 1.0);
  nn::gaussian_kl_backward(q, p, ones.data(), {grad.data(), grad.data() + n},
                           {grad.data() + 2 * n, grad.data() + 3 * n});
  expect_gradient(kl_sum, x, grad, 1e-7);
}

TEST(GaussianHead, ClampsLogVarianceAndStopsItsGradientOutsideTheRange) {
  LevelSpec spec;
  spec.latent_dim = 2;
  spec.logvar_min = -5.0;
  spec.logvar_max = 2.0;
  const float heads[4] = {0.5f, -0.5f, 3.0f /* above */, -1.0f};
  float mean[2], log_std[2];
  split_gaussian_head(spec, heads, 1, mean, log_std);
  EXPECT_EQ(mean[0], 0.5f);
  EXPECT_EQ(mean[1], -0.5f);
  EXPECT_EQ(log_std[0], 1.0f);   // 0.5 * clamp(3, -5, 2)
  EXPECT_EQ(log_std[1], -0.5f);  // 0.5 * -1
  const float d_mean[2] = {1.0f, 2.0f}, d_log_std[2] = {3.0f, 4.0f};
  float d_heads[4];
  split_gaussian_head_backward(spec, heads, 1, d_mean, d_log_std, d_heads);
  EXPECT_EQ(d_heads[0], 1.0f);
  EXPECT_EQ(d_heads[1], 2.0f);
  EXPECT_EQ(d_heads[2], 0.0f);  // clamped
  EXPECT_EQ(d_heads[3], 2.0f);  // 0.5 * 4
}

}  // namespace
}  // namespace mpyr::pyramid
