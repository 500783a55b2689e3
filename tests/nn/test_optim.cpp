// Adam against a step computed by hand, gradient-norm clipping, and schedules.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nn/adam.hpp"
#include "nn/grad_clip.hpp"
#include "nn/schedule.hpp"

namespace mpyr::nn {
namespace {

TEST(Adam, FirstTwoStepsByHand) {
  Adam<double> adam(1, AdamConfig{0.9, 0.999, 1e-8});
  std::vector<double> p = {1.0};
  std::vector<double> g = {0.5};
  adam.step(p, g, 0.1);
  // m = 0.05, v = 0.00025; bias-corrected m = 0.5, v = 0.25; p = 1 - 0.1 * 0.5 / (0.5 + 1e-8).
  EXPECT_NEAR(p[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-15);
  g[0] = -1.0;
  adam.step(p, g, 0.1);
  // m = 0.9 * 0.05 - 0.1 = -0.055, v = 0.999 * 0.00025 + 0.001 = 0.00124975,
  // m_hat = -0.055 / 0.19, v_hat = 0.00124975 / 0.001999.
  const double m_hat = -0.055 / 0.19, v_hat = 0.00124975 / 0.001999;
  EXPECT_NEAR(p[0], 1.0 - 0.1 * 0.5 / (0.5 + 1e-8) - 0.1 * m_hat / (std::sqrt(v_hat) + 1e-8),
              1e-12);
  EXPECT_EQ(adam.steps(), 2);
  EXPECT_NEAR(adam.first_moment()[0], -0.055, 1e-15);
  EXPECT_NEAR(adam.second_moment()[0], 0.00124975, 1e-15);
}

TEST(Adam, FloatFollowsDoubleAndRejectsWrongSizes) {
  Adam<float> adam_f(3);
  Adam<double> adam_d(3);
  std::vector<float> pf = {0.1f, -0.2f, 0.3f};
  std::vector<double> pd = {0.1, -0.2, 0.3};
  for (int step = 0; step < 5; ++step) {
    std::vector<float> gf = {0.3f * step, -0.1f, 0.05f};
    std::vector<double> gd = {0.3 * step, -0.1, 0.05};
    adam_f.step(pf, gf, 1e-2);
    adam_d.step(pd, gd, 1e-2);
  }
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(pf[static_cast<size_t>(i)], pd[static_cast<size_t>(i)], 1e-6);
  std::vector<float> wrong(2);
  EXPECT_THROW(adam_f.step(wrong, wrong, 1e-3), std::invalid_argument);
}

TEST(GradClip, GlobalNormAcrossBuffers) {
  std::vector<double> a = {3, 4}, b = {12};
  const double norm = clip_grad_norm<double>({a, b}, 6.5);
  EXPECT_DOUBLE_EQ(norm, 13.0);
  const double factor = 6.5 / (13.0 + 1e-6);
  EXPECT_NEAR(a[0], 3 * factor, 1e-12);
  EXPECT_NEAR(a[1], 4 * factor, 1e-12);
  EXPECT_NEAR(b[0], 12 * factor, 1e-12);
  EXPECT_NEAR(global_grad_norm<double>({a, b}), 6.5, 1e-6);
  // Below the limit nothing changes.
  std::vector<double> small = {0.3, 0.4};
  EXPECT_DOUBLE_EQ(clip_grad_norm<double>({small}, 50.0), 0.5);
  EXPECT_EQ(small, (std::vector<double>{0.3, 0.4}));
}

TEST(Schedule, ValuesAtStartMiddleEndAndBeyond) {
  const Schedule linear = Schedule::linear(0.01, 0.001, 100);
  EXPECT_DOUBLE_EQ(linear.value(0), 0.01);
  EXPECT_NEAR(linear.value(50), 0.0055, 1e-15);
  EXPECT_DOUBLE_EQ(linear.value(100), 0.001);
  EXPECT_DOUBLE_EQ(linear.value(1000), 0.001);
  const Schedule exponential = Schedule::exponential(0.04, 0.01, 10);
  EXPECT_NEAR(exponential.value(5), 0.02, 1e-15);  // geometric mean of 0.04 and 0.01
  EXPECT_NEAR(Schedule::cosine(1.0, 0.0, 10).value(5), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(Schedule::constant(3e-5).value(12345), 3e-5);
}

TEST(Schedule, ParseAndPrint) {
  const Schedule s = parse_schedule("linear:0.03:0.01:2000");
  EXPECT_EQ(s.kind, Schedule::Kind::Linear);
  EXPECT_DOUBLE_EQ(s.start, 0.03);
  EXPECT_DOUBLE_EQ(s.end, 0.01);
  EXPECT_EQ(s.steps, 2000);
  EXPECT_EQ(parse_schedule(to_string(s)).value(700), s.value(700));
  EXPECT_DOUBLE_EQ(parse_schedule("2e-5").value(9), 2e-5);
  EXPECT_THROW(parse_schedule("linear:0.1:x:10"), std::invalid_argument);
  EXPECT_THROW(parse_schedule("step:1:2:3"), std::invalid_argument);
  EXPECT_THROW(parse_schedule("exp:0:1:10"), std::invalid_argument);
  EXPECT_THROW(parse_schedule("linear:1:2"), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::nn
