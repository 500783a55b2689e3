// Activations and the Linear layer: values against closed forms, gradients against central
// finite differences in double.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nn/activation.hpp"
#include "nn/fast_math.hpp"
#include "nn/linear.hpp"
#include "nn/random.hpp"
#include "tests/nn/gradcheck.hpp"

namespace mpyr::nn {
namespace {

const Activation kAll[] = {Activation::Identity, Activation::ReLU, Activation::SiLU,
                           Activation::ELU, Activation::Tanh};

double closed_form(Activation activation, double x) {
  switch (activation) {
    case Activation::Identity:
      return x;
    case Activation::ReLU:
      return x > 0 ? x : 0;
    case Activation::SiLU:
      return x / (1 + std::exp(-x));
    case Activation::ELU:
      return x > 0 ? x : std::exp(x) - 1;
    case Activation::Tanh:
      return std::tanh(x);
  }
  return 0;
}

TEST(FastMath, ExpMatchesLibmAcrossRange) {
  for (double x = -87.0; x < 88.0; x += 0.0137) {
    const double expected = std::exp(x);
    EXPECT_NEAR(
        exp_fast(static_cast<float>(x)) / std::exp(static_cast<double>(static_cast<float>(x))), 1.0,
        1e-6)
        << "x=" << x << " expected " << expected;
  }
  EXPECT_EQ(exp_fast(-1000.0f) < 1e-37f, true);
  EXPECT_TRUE(std::isfinite(exp_fast(1000.0f)));
}

TEST(Activation, ValuesMatchClosedFormInFloatAndDouble) {
  for (Activation activation : kAll) {
    std::vector<double> pre_d, post_d(201);
    std::vector<float> pre_f, post_f(201);
    for (int i = 0; i <= 200; ++i) {
      pre_d.push_back(-10.0 + 0.1 * i);
      pre_f.push_back(static_cast<float>(pre_d.back()));
    }
    activation_forward(activation, pre_d.data(), post_d.data(), 201);
    activation_forward(activation, pre_f.data(), post_f.data(), 201);
    for (int i = 0; i <= 200; ++i) {
      const double expected = closed_form(activation, pre_d[static_cast<size_t>(i)]);
      EXPECT_NEAR(post_d[static_cast<size_t>(i)], expected, 1e-14)
          << activation_name(activation) << " double x=" << pre_d[static_cast<size_t>(i)];
      EXPECT_NEAR(post_f[static_cast<size_t>(i)],
                  closed_form(activation, pre_f[static_cast<size_t>(i)]),
                  2e-6 * (1 + std::abs(expected)))
          << activation_name(activation) << " float x=" << pre_f[static_cast<size_t>(i)];
    }
  }
}

TEST(Activation, NamesRoundTrip) {
  for (Activation activation : kAll)
    EXPECT_EQ(parse_activation(activation_name(activation)), activation);
  EXPECT_FALSE(parse_activation("gelu").has_value());
}

TEST(Activation, BackwardMatchesFiniteDifferences) {
  for (Activation activation : kAll) {
    // Points away from the ReLU/ELU kink at 0, where the derivative is not defined.
    std::vector<double> pre = {-3.1, -1.7, -0.4, -0.05, 0.07, 0.6, 1.3, 2.9};
    const int n = static_cast<int>(pre.size());
    std::vector<double> post(pre.size()), weights = {0.3, -1.2, 0.7, 2.0, -0.4, 1.1, 0.9, -0.8};
    activation_forward(activation, pre.data(), post.data(), n);
    std::vector<double> d_pre(pre.size());
    activation_backward(activation, pre.data(), post.data(), weights.data(), d_pre.data(), n);
    auto loss = [&] {
      std::vector<double> out(pre.size());
      activation_forward(activation, pre.data(), out.data(), n);
      double sum = 0;
      for (int i = 0; i < n; ++i)
        sum += weights[static_cast<size_t>(i)] * out[static_cast<size_t>(i)];
      return sum;
    };
    test::expect_gradient(pre.data(), d_pre.data(), n, loss,
                          std::string(activation_name(activation)) + " d_pre");
  }
}

// One Linear layer with each activation: dW, db and dx against finite differences of
// L = sum(R * f(xW + b)) for a fixed random R.
TEST(Linear, BackwardMatchesFiniteDifferences) {
  const int batch = 5, in = 7, out = 6;
  for (Activation activation : kAll) {
    Random random(11);
    auto fill = [&](std::vector<double>& v, size_t size) {
      v.resize(size);
      for (double& x : v) x = random.uniform(-1, 1);
    };
    std::vector<double> x, w, b, r;
    fill(x, batch * in);
    fill(w, in * out);
    fill(b, out);
    fill(r, batch * out);
    auto loss = [&] {
      std::vector<double> pre(batch * out), post(batch * out);
      linear_forward(x.data(), w.data(), b.data(), batch, in, out, activation, pre.data(),
                     post.data());
      double sum = 0;
      for (size_t i = 0; i < post.size(); ++i) sum += r[i] * post[i];
      return sum;
    };
    std::vector<double> pre(batch * out), post(batch * out);
    linear_forward(x.data(), w.data(), b.data(), batch, in, out, activation, pre.data(),
                   post.data());
    // Hand-checkable forward: row 0, column 0 of x W + b.
    double expected = b[0];
    for (int p = 0; p < in; ++p)
      expected += x[static_cast<size_t>(p)] * w[static_cast<size_t>(p * out)];
    EXPECT_NEAR(pre[0], expected, 1e-14);
    std::vector<double> d_post = r, d_w(in * out, 0.0), d_b(out, 0.0), d_x(batch * in);
    linear_backward(x.data(), w.data(), pre.data(), post.data(), batch, in, out, activation,
                    d_post.data(), d_w.data(), d_b.data(), d_x.data());
    const std::string name(activation_name(activation));
    test::expect_gradient(w.data(), d_w.data(), in * out, loss, name + " dW");
    test::expect_gradient(b.data(), d_b.data(), out, loss, name + " db");
    test::expect_gradient(x.data(), d_x.data(), batch * in, loss, name + " dx");
  }
}

TEST(Linear, BackwardAccumulatesParameterGradients) {
  const int batch = 3, in = 2, out = 2;
  std::vector<double> x = {1, 2, 3, 4, 5, 6}, w = {1, 0, 0, 1}, b = {0, 0};
  std::vector<double> pre(6), post(6);
  linear_forward(x.data(), w.data(), b.data(), batch, in, out, Activation::Identity, pre.data(),
                 post.data());
  std::vector<double> d_w(4, 10.0), d_b(2, 1.0);
  std::vector<double> d_post(6, 1.0);
  linear_backward(x.data(), w.data(), pre.data(), post.data(), batch, in, out, Activation::Identity,
                  d_post.data(), d_w.data(), d_b.data(), static_cast<double*>(nullptr));
  // dW = x^T * ones: column sums of x (9, 12) on top of the 10 already there.
  EXPECT_EQ(d_w, (std::vector<double>{19, 19, 22, 22}));
  EXPECT_EQ(d_b, (std::vector<double>{4, 4}));
}

}  // namespace
}  // namespace mpyr::nn
