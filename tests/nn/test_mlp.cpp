// Whole-MLP checks: finite-difference gradients in double, float/double agreement, seeded and
// bit-identical results, workspace reuse.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "nn/gemm.hpp"
#include "nn/mlp.hpp"
#include "nn/random.hpp"
#include "tests/nn/gradcheck.hpp"

namespace mpyr::nn {
namespace {

std::vector<double> random_vector(size_t size, uint64_t seed) {
  Random random(seed);
  std::vector<double> v(size);
  for (double& x : v) x = random.uniform(-1, 1);
  return v;
}

TEST(Mlp, GradientsMatchFiniteDifferencesForEveryActivation) {
  for (Activation hidden :
       {Activation::SiLU, Activation::ReLU, Activation::ELU, Activation::Tanh}) {
    Mlp<double> mlp({{6, 9, 7, 4}, hidden, Activation::Tanh});
    mlp.init(3);
    const int batch = 4;
    std::vector<double> x = random_vector(batch * 6, 1), r = random_vector(batch * 4, 2);
    auto loss = [&] {
      const double* out = mlp.forward(x.data(), batch);
      double sum = 0;
      for (int i = 0; i < batch * 4; ++i) sum += r[static_cast<size_t>(i)] * out[i];
      return sum;
    };
    loss();
    mlp.zero_grad();
    std::vector<double> d_x(x.size());
    mlp.backward(r.data(), d_x.data());
    const std::vector<double> grads(mlp.gradients().begin(), mlp.gradients().end());
    const std::string name(activation_name(hidden));
    for (int layer = 0; layer < mlp.num_layers(); ++layer) {
      const int64_t w_offset = mlp.weight(layer) - mlp.parameters().data();
      const int64_t b_offset = mlp.bias(layer) - mlp.parameters().data();
      test::expect_gradient(mlp.weight(layer), grads.data() + w_offset,
                            mlp.layer_in(layer) * mlp.layer_out(layer), loss,
                            name + " W" + std::to_string(layer));
      test::expect_gradient(mlp.bias(layer), grads.data() + b_offset, mlp.layer_out(layer), loss,
                            name + " b" + std::to_string(layer));
    }
    test::expect_gradient(x.data(), d_x.data(), static_cast<int>(x.size()), loss, name + " dx");
  }
}

TEST(Mlp, BackwardAccumulatesUntilZeroGrad) {
  Mlp<double> mlp({{3, 5, 2}});
  mlp.init(1);
  std::vector<double> x = random_vector(6, 4), d = random_vector(4, 5);
  mlp.forward(x.data(), 2);
  mlp.zero_grad();
  mlp.backward(d.data());
  const std::vector<double> once(mlp.gradients().begin(), mlp.gradients().end());
  mlp.backward(d.data());
  for (size_t i = 0; i < once.size(); ++i) EXPECT_DOUBLE_EQ(mlp.gradients()[i], 2 * once[i]);
  // accumulate = false overwrites whatever was there.
  mlp.backward(d.data(), nullptr, false);
  for (size_t i = 0; i < once.size(); ++i) EXPECT_DOUBLE_EQ(mlp.gradients()[i], once[i]);
}

TEST(Mlp, FloatMatchesDoubleReference) {
  MlpConfig config{{20, 64, 48, 5}, Activation::SiLU, Activation::Identity};
  Mlp<float> f32(config);
  Mlp<double> f64(config);
  f64.init(9);
  for (size_t i = 0; i < f64.parameters().size(); ++i)
    f32.parameters()[i] = static_cast<float>(f64.parameters()[i]);
  const int batch = 33;
  std::vector<double> x = random_vector(batch * 20, 8), d = random_vector(batch * 5, 10);
  std::vector<float> xf(x.begin(), x.end()), df(d.begin(), d.end());
  const float* out_f = f32.forward(xf.data(), batch);
  const double* out_d = f64.forward(x.data(), batch);
  for (int i = 0; i < batch * 5; ++i) EXPECT_NEAR(out_f[i], out_d[i], 1e-5);
  f32.zero_grad();
  f64.zero_grad();
  f32.backward(df.data());
  f64.backward(d.data());
  for (size_t i = 0; i < f64.gradients().size(); ++i)
    EXPECT_NEAR(f32.gradients()[i], f64.gradients()[i], 1e-4 * (1 + std::abs(f64.gradients()[i])));
}

TEST(Mlp, InitIsSeededAndBounded) {
  Mlp<float> a({{10, 8, 3}}), b({{10, 8, 3}}), c({{10, 8, 3}});
  a.init(42);
  b.init(42);
  c.init(43);
  EXPECT_EQ(0, std::memcmp(a.parameters().data(), b.parameters().data(),
                           a.parameters().size() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(a.parameters().data(), c.parameters().data(),
                           a.parameters().size() * sizeof(float)));
  // PyTorch's default bound 1/sqrt(fan_in): 1/sqrt(10) for layer 0, 1/sqrt(8) for layer 1.
  for (int i = 0; i < 80; ++i) EXPECT_LE(std::abs(a.weight(0)[i]), 1.0f / std::sqrt(10.0f));
  for (int i = 0; i < 24; ++i) EXPECT_LE(std::abs(a.weight(1)[i]), 1.0f / std::sqrt(8.0f));
}

TEST(Mlp, IdenticalInputsGiveBitIdenticalOutputsAndGradients) {
  for (int threads : {1, 2}) {
    set_num_threads(threads);
    MlpConfig config{{37, 256, 130, 11}, Activation::SiLU, Activation::Identity};
    std::vector<std::vector<float>> outputs, gradients;
    for (int run = 0; run < 2; ++run) {
      Mlp<float> mlp(config);
      mlp.init(5);
      std::vector<double> x = random_vector(300 * 37, 6), d = random_vector(300 * 11, 7);
      std::vector<float> xf(x.begin(), x.end()), df(d.begin(), d.end());
      const float* out = mlp.forward(xf.data(), 300);
      outputs.emplace_back(out, out + 300 * 11);
      mlp.zero_grad();
      mlp.backward(df.data());
      gradients.emplace_back(mlp.gradients().begin(), mlp.gradients().end());
    }
    EXPECT_EQ(0, std::memcmp(outputs[0].data(), outputs[1].data(), outputs[0].size() * 4));
    EXPECT_EQ(0, std::memcmp(gradients[0].data(), gradients[1].data(), gradients[0].size() * 4));
  }
  set_num_threads(1);
}

TEST(Mlp, InferMatchesForwardAndForbidsBackward) {
  Mlp<float> mlp({{9, 33, 17, 4}, Activation::ELU, Activation::Tanh});
  mlp.init(8);
  std::vector<double> x = random_vector(50 * 9, 9);
  std::vector<float> xf(x.begin(), x.end()), d(50 * 4, 1.0f);
  const float* trained = mlp.forward(xf.data(), 50);
  const std::vector<float> expected(trained, trained + 50 * 4);
  const float* inferred = mlp.infer(xf.data(), 50);
  EXPECT_EQ(0, std::memcmp(expected.data(), inferred, expected.size() * sizeof(float)));
  EXPECT_THROW(mlp.backward(d.data()), std::logic_error);
  Mlp<float> fresh({{9, 4}});
  EXPECT_THROW(fresh.backward(d.data()), std::logic_error);
}

TEST(Mlp, WorkspaceIsReusedForSmallerBatches) {
  Mlp<float> mlp({{4, 8, 2}});
  mlp.init(1);
  mlp.reserve(64);
  std::vector<float> x(64 * 4, 0.5f);
  const float* first = mlp.forward(x.data(), 64);
  const float* second = mlp.forward(x.data(), 10);
  EXPECT_EQ(first, second);
}

TEST(Mlp, RejectsBadConfig) {
  EXPECT_THROW(Mlp<float>({{4}}), std::invalid_argument);
  EXPECT_THROW(Mlp<float>({{4, 0, 2}}), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::nn
