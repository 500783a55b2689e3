// PPO loss: hand-computed values for a tiny batch (both value-loss variants), and gradients
// against central finite differences in double, alone and through the diagonal Gaussian and an
// actor MLP (fixed log-std).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "nn/gaussian.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "rl/ppo_loss.hpp"

namespace mpyr::rl {
namespace {

// ρ = (1.5, 0.5, 0.5), A = (2, 2, -1): min(ρA, clip(ρ)A) = (2.4 clipped, 1 unclipped, -0.8
// clipped), so L_π = -2.6 / 3 and only sample 1 has a gradient, -ρA/3 = -1/3.
TEST(PpoLoss, HandComputedTinyBatch) {
  const double old_lp[3] = {-1.0, 0.5, 2.0};
  const double new_lp[3] = {-1.0 + std::log(1.5), 0.5 + std::log(0.5), 2.0 + std::log(0.5)};
  const double adv[3] = {2, 2, -1};
  const double v[3] = {1, 2, 3}, v_old[3] = {1.5, 2, 2}, ret[3] = {0, 2, 5}, ent[3] = {1, 1, 1};
  double d_lp[3], d_v[3], d_ent[3];
  PpoLossConfig config;
  config.value_coef = 0.5;
  config.entropy_coef = 0.01;
  PpoLossTerms t = ppo_loss<double>(config, 3, new_lp, old_lp, adv, v, v_old, ret, ent, d_lp, d_v, d_ent);
  EXPECT_NEAR(t.policy, -2.6 / 3, 1e-12);
  EXPECT_NEAR(t.value, 5.0 / 3, 1e-12);
  EXPECT_NEAR(t.entropy, 1.0, 1e-12);
  EXPECT_NEAR(t.total, -2.6 / 3 + 0.5 * 5.0 / 3 - 0.01, 1e-12);
  EXPECT_NEAR(t.clip_fraction, 1.0, 1e-12);
  EXPECT_NEAR(d_lp[0], 0.0, 1e-12);
  EXPECT_NEAR(d_lp[1], -1.0 / 3, 1e-12);
  EXPECT_NEAR(d_lp[2], 0.0, 1e-12);
  EXPECT_NEAR(d_v[0], 1.0 / 3, 1e-12);
  EXPECT_NEAR(d_v[1], 0.0, 1e-12);
  EXPECT_NEAR(d_v[2], -2.0 / 3, 1e-12);
  EXPECT_NEAR(d_ent[0], -0.01 / 3, 1e-12);

  // Clipped value loss: V_clipped = (1.3, 2, 2.2); the clipped errors (1.3, 0, -2.8) dominate for
  // samples 0 and 2, whose V moved more than 0.2, so their value gradient is zero.
  config.clip_value = true;
  t = ppo_loss<double>(config, 3, new_lp, old_lp, adv, v, v_old, ret, ent, d_lp, d_v, d_ent);
  EXPECT_NEAR(t.value, (1.69 + 0.0 + 7.84) / 3, 1e-12);
  EXPECT_NEAR(d_v[0], 0.0, 1e-12);
  EXPECT_NEAR(d_v[2], 0.0, 1e-12);
}

double central_difference(const std::function<double()>& f, double& x, double h) {
  const double saved = x;
  x = saved + h;
  const double plus = f();
  x = saved - h;
  const double minus = f();
  x = saved;
  return (plus - minus) / (2 * h);
}

TEST(PpoLoss, GradientMatchesFiniteDifferences) {
  const int batch = 24;
  nn::Random random(11);
  std::vector<double> old_lp(batch), new_lp(batch), adv(batch), v(batch), v_old(batch), ret(batch), ent(batch);
  for (int i = 0; i < batch; ++i) {
    old_lp[i] = random.uniform(-3, 0);
    new_lp[i] = old_lp[i] + random.uniform(-0.4, 0.4);  // both sides of the clip range
    adv[i] = random.uniform(-2, 2);
    v_old[i] = random.uniform(-1, 1);
    v[i] = v_old[i] + random.uniform(-0.5, 0.5);
    ret[i] = random.uniform(-2, 2);
    ent[i] = random.uniform(0, 2);
  }
  for (const bool clip_value : {false, true}) {
    PpoLossConfig config;
    config.clip_value = clip_value;
    config.entropy_coef = 0.03;
    std::vector<double> d_lp(batch), d_v(batch), d_ent(batch), scratch(3 * batch);
    ppo_loss<double>(config, batch, new_lp.data(), old_lp.data(), adv.data(), v.data(), v_old.data(), ret.data(),
                     ent.data(), d_lp.data(), d_v.data(), d_ent.data());
    auto loss = [&] {
      return ppo_loss<double>(config, batch, new_lp.data(), old_lp.data(), adv.data(), v.data(), v_old.data(),
                              ret.data(), ent.data(), scratch.data(), scratch.data() + batch,
                              scratch.data() + 2 * batch)
          .total;
    };
    int zero_policy_gradients = 0;
    for (int i = 0; i < batch; ++i) {
      EXPECT_NEAR(d_lp[i], central_difference(loss, new_lp[i], 1e-6), 1e-7) << i;
      EXPECT_NEAR(d_v[i], central_difference(loss, v[i], 1e-6), 1e-7) << i;
      EXPECT_NEAR(d_ent[i], central_difference(loss, ent[i], 1e-6), 1e-7) << i;
      zero_policy_gradients += d_lp[i] == 0.0;
    }
    // The sample set covers both branches of the clipped surrogate.
    EXPECT_GT(zero_policy_gradients, 0);
    EXPECT_LT(zero_policy_gradients, batch);
  }
}

// L(θ) = ppo_loss(log N(a | actor_θ(o), σ²)): the analytic chain dL/dlogp -> d mean (through
// nn's Gaussian) -> actor parameters, against finite differences on the actor's parameters and
// on the Gaussian mean.
TEST(PpoLoss, GradientThroughGaussianAndActorMatchesFiniteDifferences) {
  const int batch = 16, obs_dim = 3, act_dim = 2;
  nn::Mlp<double> actor({{obs_dim, 8, act_dim}, nn::Activation::SiLU, nn::Activation::Identity});
  actor.init(5);
  nn::Random random(13);
  std::vector<double> obs(batch * obs_dim), actions(batch * act_dim), old_lp(batch), adv(batch);
  for (auto& x : obs) x = random.uniform(-1, 1);
  const std::vector<double> log_std = {-0.5, -1.0};
  // Actions near the current mean, so that the ratios straddle the clip range.
  const double* mean0 = actor.forward(obs.data(), batch);
  for (int i = 0; i < batch * act_dim; ++i) actions[i] = mean0[i] + 0.3 * random.normal();
  std::vector<double> lp(batch);
  nn::gaussian_log_prob<double>({mean0, log_std.data(), true, batch, act_dim}, actions.data(), lp.data());
  for (int i = 0; i < batch; ++i) {
    old_lp[i] = lp[i] + random.uniform(-0.3, 0.3);
    adv[i] = random.uniform(-1, 1);
  }
  const std::vector<double> zeros(batch, 0.0);
  std::vector<double> d_lp(batch), d_v(batch), d_mean(batch * act_dim);
  PpoLossConfig config;
  auto loss_of_mean = [&](const double* mean) {
    std::vector<double> new_lp(batch), g1(batch), g2(batch);
    nn::gaussian_log_prob<double>({mean, log_std.data(), true, batch, act_dim}, actions.data(), new_lp.data());
    return ppo_loss<double>(config, batch, new_lp.data(), old_lp.data(), adv.data(), zeros.data(), zeros.data(),
                            zeros.data(), nullptr, g1.data(), g2.data(), nullptr)
        .total;
  };
  auto loss_of_parameters = [&] { return loss_of_mean(actor.forward(obs.data(), batch)); };

  // Analytic gradient.
  const double* mean = actor.forward(obs.data(), batch);
  std::vector<double> new_lp(batch);
  const nn::DiagGaussian<double> gaussian{mean, log_std.data(), true, batch, act_dim};
  nn::gaussian_log_prob<double>(gaussian, actions.data(), new_lp.data());
  ppo_loss<double>(config, batch, new_lp.data(), old_lp.data(), adv.data(), zeros.data(), zeros.data(),
                   zeros.data(), nullptr, d_lp.data(), d_v.data(), nullptr);
  nn::gaussian_log_prob_backward<double>(gaussian, actions.data(), d_lp.data(), {d_mean.data(), nullptr});
  std::vector<double> mean_copy(mean, mean + batch * act_dim);
  actor.backward(d_mean.data(), nullptr, false);
  const std::vector<double> grad(actor.gradients().begin(), actor.gradients().end());

  for (int i = 0; i < batch * act_dim; ++i) {
    auto f = [&] { return loss_of_mean(mean_copy.data()); };
    EXPECT_NEAR(d_mean[i], central_difference(f, mean_copy[i], 1e-6), 1e-7) << i;
  }
  double max_grad = 0.0;
  auto parameters = actor.parameters();
  for (size_t p = 0; p < parameters.size(); ++p) {
    const double fd = central_difference(loss_of_parameters, parameters[p], 1e-6);
    EXPECT_NEAR(grad[p], fd, 1e-6 + 1e-5 * std::fabs(fd)) << p;
    max_grad = std::max(max_grad, std::fabs(grad[p]));
  }
  EXPECT_GT(max_grad, 1e-3);  // the check is not vacuous
}

TEST(PpoLoss, NormalizeAdvantagesGivesZeroMeanUnitStd) {
  std::vector<float> a = {1, 2, 3, 4, 10};
  normalize_advantages(a.data(), 5);
  double mean = 0, sq = 0;
  for (float x : a) mean += x / 5.0;
  for (float x : a) sq += (x - mean) * (x - mean) / 5.0;
  EXPECT_NEAR(mean, 0.0, 1e-6);
  EXPECT_NEAR(sq, 1.0, 1e-5);
  EXPECT_NEAR(a[4], (10 - 4) / std::sqrt(10.0), 1e-5);
}

}  // namespace
}  // namespace mpyr::rl
