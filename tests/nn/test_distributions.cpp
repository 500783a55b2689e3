// Diagonal Gaussian (sample, log_prob, entropy, KL) and categorical: values against closed forms
// or Monte Carlo, gradients against finite differences in double.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "nn/categorical.hpp"
#include "nn/gaussian.hpp"
#include "nn/random.hpp"
#include "tests/nn/gradcheck.hpp"

namespace mpyr::nn {
namespace {

std::vector<double> random_vector(size_t size, uint64_t seed, double low = -1, double high = 1) {
  Random random(seed);
  std::vector<double> v(size);
  for (double& x : v) x = random.uniform(low, high);
  return v;
}

double sum(const std::vector<double>& values, const std::vector<double>& weights) {
  double total = 0;
  for (size_t i = 0; i < values.size(); ++i) total += values[i] * weights[i];
  return total;
}

constexpr int kBatch = 4, kDim = 3;

TEST(Gaussian, LogProbAndEntropyMatchClosedForm) {
  const std::vector<double> mean = {0.5, -1.0}, log_std = {std::log(2.0), std::log(0.5)};
  const std::vector<double> x = {1.5, -1.25};
  DiagGaussian<double> g{mean.data(), log_std.data(), true, 1, 2};
  double log_prob = 0, entropy = 0;
  gaussian_log_prob(g, x.data(), &log_prob);
  gaussian_entropy(g, &entropy);
  // N(1.5 | 0.5, 2^2) * N(-1.25 | -1, 0.5^2) written out.
  const double density = std::exp(-0.5 * 0.25) / (2.0 * std::sqrt(2 * std::numbers::pi)) *
                         std::exp(-0.5 * 0.25) / (0.5 * std::sqrt(2 * std::numbers::pi));
  EXPECT_NEAR(log_prob, std::log(density), 1e-12);
  EXPECT_NEAR(entropy,
              0.5 * std::log(2 * std::numbers::pi * std::numbers::e * 4.0) +
                  0.5 * std::log(2 * std::numbers::pi * std::numbers::e * 0.25),
              1e-12);
}

TEST(Gaussian, LogProbGradientsSharedAndPerRowLogStd) {
  for (bool shared : {true, false}) {
    std::vector<double> mean = random_vector(kBatch * kDim, 1);
    std::vector<double> log_std = random_vector(shared ? kDim : kBatch * kDim, 2, -1.0, 0.5);
    std::vector<double> x = random_vector(kBatch * kDim, 3, -2, 2);
    const std::vector<double> weights = random_vector(kBatch, 4);
    auto loss = [&] {
      std::vector<double> out(kBatch);
      gaussian_log_prob(DiagGaussian<double>{mean.data(), log_std.data(), shared, kBatch, kDim},
                        x.data(), out.data());
      return sum(out, weights);
    };
    std::vector<double> d_mean(mean.size()), d_log_std(log_std.size()), d_x(x.size());
    gaussian_log_prob_backward(
        DiagGaussian<double>{mean.data(), log_std.data(), shared, kBatch, kDim}, x.data(),
        weights.data(), DiagGaussianGrad<double>{d_mean.data(), d_log_std.data()}, d_x.data());
    test::expect_gradient(mean.data(), d_mean.data(), static_cast<int>(mean.size()), loss,
                          "d_mean");
    test::expect_gradient(log_std.data(), d_log_std.data(), static_cast<int>(log_std.size()), loss,
                          shared ? "d_log_std shared" : "d_log_std per row");
    test::expect_gradient(x.data(), d_x.data(), static_cast<int>(x.size()), loss, "d_x");
  }
}

TEST(Gaussian, EntropyGradient) {
  std::vector<double> mean(kBatch * kDim, 0.0), log_std = random_vector(kBatch * kDim, 5);
  const std::vector<double> weights = random_vector(kBatch, 6);
  auto loss = [&] {
    std::vector<double> out(kBatch);
    gaussian_entropy(DiagGaussian<double>{mean.data(), log_std.data(), false, kBatch, kDim},
                     out.data());
    return sum(out, weights);
  };
  std::vector<double> d_log_std(log_std.size());
  gaussian_entropy_backward(DiagGaussian<double>{mean.data(), log_std.data(), false, kBatch, kDim},
                            weights.data(), DiagGaussianGrad<double>{nullptr, d_log_std.data()});
  test::expect_gradient(log_std.data(), d_log_std.data(), static_cast<int>(log_std.size()), loss,
                        "entropy d_log_std");
}

TEST(Gaussian, ReparameterisedSampleGradientAndMoments) {
  std::vector<double> mean = random_vector(kBatch * kDim, 7), log_std = random_vector(kDim, 8);
  std::vector<double> noise(kBatch * kDim);
  Random random(9);
  fill_standard_normal(noise.data(), static_cast<int64_t>(noise.size()), random);
  const std::vector<double> weights = random_vector(kBatch * kDim, 10);
  auto loss = [&] {
    std::vector<double> sample(kBatch * kDim);
    gaussian_sample(DiagGaussian<double>{mean.data(), log_std.data(), true, kBatch, kDim},
                    noise.data(), sample.data());
    return sum(sample, weights);
  };
  std::vector<double> d_mean(mean.size()), d_log_std(log_std.size());
  gaussian_sample_backward(DiagGaussian<double>{mean.data(), log_std.data(), true, kBatch, kDim},
                           noise.data(), weights.data(),
                           DiagGaussianGrad<double>{d_mean.data(), d_log_std.data()});
  test::expect_gradient(mean.data(), d_mean.data(), static_cast<int>(mean.size()), loss,
                        "sample d_mean");
  test::expect_gradient(log_std.data(), d_log_std.data(), kDim, loss, "sample d_log_std");

  // Moments of many draws: mean 0.3, std 2.
  const int draws = 200000;
  std::vector<double> many_mean(draws, 0.3), one_log_std = {std::log(2.0)}, many_noise(draws),
                                             samples(draws);
  fill_standard_normal(many_noise.data(), draws, random);
  gaussian_sample(DiagGaussian<double>{many_mean.data(), one_log_std.data(), true, draws, 1},
                  many_noise.data(), samples.data());
  double m = 0, v = 0;
  for (double s : samples) m += s / draws;
  for (double s : samples) v += (s - m) * (s - m) / draws;
  EXPECT_NEAR(m, 0.3, 0.02);
  EXPECT_NEAR(v, 4.0, 0.06);
}

TEST(GaussianKl, ZeroForIdenticalAndMatchesMonteCarlo) {
  const std::vector<double> mean_q = {0.2, -0.4}, log_std_q = {-0.3, 0.1};
  const std::vector<double> mean_p = {-0.1, 0.5}, log_std_p = {0.2, -0.2};
  DiagGaussian<double> q{mean_q.data(), log_std_q.data(), false, 1, 2};
  DiagGaussian<double> p{mean_p.data(), log_std_p.data(), false, 1, 2};
  double kl_same = 1, kl = 0;
  gaussian_kl(q, q, &kl_same);
  EXPECT_NEAR(kl_same, 0.0, 1e-15);
  gaussian_kl(q, p, &kl);
  // KL = E_q[log q(z) - log p(z)] estimated from samples of q.
  Random random(12);
  const int draws = 400000;
  double estimate = 0;
  for (int i = 0; i < draws; ++i) {
    double z[2];
    for (int d = 0; d < 2; ++d) z[d] = mean_q[d] + std::exp(log_std_q[d]) * random.normal();
    double log_q = 0, log_p = 0;
    gaussian_log_prob(q, z, &log_q);
    gaussian_log_prob(p, z, &log_p);
    estimate += (log_q - log_p) / draws;
  }
  EXPECT_GT(kl, 0.0);
  EXPECT_NEAR(kl, estimate, 5e-3);
}

TEST(GaussianKl, GradientsMatchFiniteDifferences) {
  std::vector<double> mean_q = random_vector(kBatch * kDim, 13),
                      log_std_q = random_vector(kBatch * kDim, 14);
  std::vector<double> mean_p = random_vector(kBatch * kDim, 15),
                      log_std_p = random_vector(kBatch * kDim, 16);
  const std::vector<double> weights = random_vector(kBatch, 17);
  auto loss = [&] {
    std::vector<double> out(kBatch);
    gaussian_kl(DiagGaussian<double>{mean_q.data(), log_std_q.data(), false, kBatch, kDim},
                DiagGaussian<double>{mean_p.data(), log_std_p.data(), false, kBatch, kDim},
                out.data());
    return sum(out, weights);
  };
  const size_t n = mean_q.size();
  std::vector<double> dmq(n), dlq(n), dmp(n), dlp(n);
  gaussian_kl_backward(DiagGaussian<double>{mean_q.data(), log_std_q.data(), false, kBatch, kDim},
                       DiagGaussian<double>{mean_p.data(), log_std_p.data(), false, kBatch, kDim},
                       weights.data(), DiagGaussianGrad<double>{dmq.data(), dlq.data()},
                       DiagGaussianGrad<double>{dmp.data(), dlp.data()});
  const int count = static_cast<int>(n);
  test::expect_gradient(mean_q.data(), dmq.data(), count, loss, "kl d_mean_q");
  test::expect_gradient(log_std_q.data(), dlq.data(), count, loss, "kl d_log_std_q");
  test::expect_gradient(mean_p.data(), dmp.data(), count, loss, "kl d_mean_p");
  test::expect_gradient(log_std_p.data(), dlp.data(), count, loss, "kl d_log_std_p");
}

TEST(Categorical, LogSoftmaxNormalisesAndSurvivesLargeLogits) {
  const std::vector<double> logits = {1000.0, 1001.0, 999.0, 0.0, 0.0, 0.0};
  std::vector<double> log_probs(6);
  categorical_log_softmax(logits.data(), 2, 3, log_probs.data());
  for (int row = 0; row < 2; ++row) {
    double total = 0;
    for (int k = 0; k < 3; ++k) total += std::exp(log_probs[static_cast<size_t>(row * 3 + k)]);
    EXPECT_NEAR(total, 1.0, 1e-12);
  }
  EXPECT_NEAR(log_probs[3], -std::log(3.0), 1e-12);
}

TEST(Categorical, LogProbAndEntropyGradients) {
  std::vector<double> logits = random_vector(kBatch * 3, 18, -2, 2);
  const std::vector<int> actions = {0, 2, 1, 2};
  const std::vector<double> weights = random_vector(kBatch, 19);
  auto log_prob_loss = [&] {
    std::vector<double> out(kBatch);
    categorical_log_prob(logits.data(), kBatch, 3, actions.data(), out.data());
    return sum(out, weights);
  };
  auto entropy_loss = [&] {
    std::vector<double> out(kBatch);
    categorical_entropy(logits.data(), kBatch, 3, out.data());
    return sum(out, weights);
  };
  std::vector<double> d_lp(logits.size()), d_h(logits.size());
  categorical_log_prob_backward(logits.data(), kBatch, 3, actions.data(), weights.data(),
                                d_lp.data());
  categorical_entropy_backward(logits.data(), kBatch, 3, weights.data(), d_h.data());
  test::expect_gradient(logits.data(), d_lp.data(), kBatch * 3, log_prob_loss, "log_prob d_logits");
  test::expect_gradient(logits.data(), d_h.data(), kBatch * 3, entropy_loss, "entropy d_logits");
  // Uniform logits: entropy log 3.
  const std::vector<double> flat(3, 0.7);
  double entropy = 0;
  categorical_entropy(flat.data(), 1, 3, &entropy);
  EXPECT_NEAR(entropy, std::log(3.0), 1e-12);
  const int bad_action = 3;
  double out = 0;
  EXPECT_THROW(categorical_log_prob(flat.data(), 1, 3, &bad_action, &out), std::out_of_range);
}

TEST(Categorical, SampleFrequenciesFollowSoftmax) {
  const int draws = 60000;
  std::vector<double> logits;
  for (int i = 0; i < draws; ++i) logits.insert(logits.end(), {0.0, std::log(2.0), std::log(5.0)});
  std::vector<int> actions(draws);
  Random random(20);
  categorical_sample(logits.data(), draws, 3, random, actions.data());
  int counts[3] = {};
  for (int a : actions) ++counts[a];
  EXPECT_NEAR(counts[0] / double(draws), 1.0 / 8, 0.006);
  EXPECT_NEAR(counts[1] / double(draws), 2.0 / 8, 0.008);
  EXPECT_NEAR(counts[2] / double(draws), 5.0 / 8, 0.008);
}

}  // namespace
}  // namespace mpyr::nn
