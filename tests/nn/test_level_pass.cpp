// Fused level pass against running every environment alone through its own chain of decoders.
#include <gtest/gtest.h>

#include <vector>

#include "nn/level_pass.hpp"
#include "nn/random.hpp"

namespace mpyr::nn {
namespace {

constexpr int kEnvs = 12, kProprio = 7, kLatent = 4, kAction = 5;

std::vector<float> random_floats(size_t size, uint64_t seed) {
  Random random(seed);
  std::vector<float> v(size);
  for (float& x : v) x = static_cast<float>(random.uniform(-1, 1));
  return v;
}

// Input row of one decoder for one env, built independently of LevelPass's gather.
std::vector<float> input_row(const float* latent, const float* proprio, int phase, int phases,
                             const RunningNormalizer* normalizer) {
  std::vector<float> row(latent, latent + kLatent);
  std::vector<float> p(proprio, proprio + kProprio);
  if (normalizer != nullptr) normalizer->normalize(p.data(), p.data(), 1);
  row.insert(row.end(), p.begin(), p.end());
  for (int k = 0; k < phases; ++k) row.push_back(k == phase ? 1.0f : 0.0f);
  return row;
}

struct Pyramid {
  Mlp<float> d3{{{kLatent + kProprio + 2, 16, kLatent}}};
  Mlp<float> d2{{{kLatent + kProprio + 5, 16, kLatent}}};
  Mlp<float> d1{{{kLatent + kProprio, 32, 16, kAction}}};
  RunningNormalizer normalizer{kProprio};
  Pyramid() {
    d3.init(1);
    d2.init(2);
    d1.init(3);
    const std::vector<float> samples = random_floats(50 * kProprio, 4);
    normalizer.update(samples.data(), 50);
  }
};

TEST(LevelPass, MatchesEachEnvironmentRunAlone) {
  Pyramid pyramid;
  LevelPass pass({{&pyramid.d3, kLatent, 2, &pyramid.normalizer},
                  {&pyramid.d2, kLatent, 5, &pyramid.normalizer},
                  {&pyramid.d1, kLatent, 0, nullptr}},
                 kProprio);
  const std::vector<float> proprio = random_floats(kEnvs * kProprio, 5);
  const std::vector<float> z3 = random_floats(kEnvs * kLatent, 6);
  const std::vector<float> residual2 = random_floats(kEnvs * kLatent, 7);
  // z2 and z1 hold the commands from earlier steps; envs not at a boundary keep theirs.
  std::vector<float> z2 = random_floats(kEnvs * kLatent, 8), z1 = random_floats(kEnvs * kLatent, 9);
  std::vector<float> z0(kEnvs * kAction, -99.0f);
  std::vector<int> phase3(kEnvs), phase2(kEnvs);
  for (int env = 0; env < kEnvs; ++env) {
    phase3[static_cast<size_t>(env)] = env % 2;
    phase2[static_cast<size_t>(env)] = env % 5;
  }
  const std::vector<int> at_z3 = {9, 1, 4}, at_z2 = {0, 1, 3, 4, 6, 9, 11};
  std::vector<int> all(kEnvs);
  for (int env = 0; env < kEnvs; ++env) all[static_cast<size_t>(env)] = env;

  // Expected values, one env at a time with batch 1.
  std::vector<float> want_z2 = z2, want_z1 = z1, want_z0(kEnvs * kAction);
  for (int env : at_z3) {
    const auto row = input_row(&z3[env * kLatent], &proprio[env * kProprio], phase3[env], 2,
                               &pyramid.normalizer);
    const float* out = pyramid.d3.forward(row.data(), 1);
    for (int c = 0; c < kLatent; ++c)
      want_z2[env * kLatent + c] = out[c] + residual2[env * kLatent + c];
  }
  for (int env : at_z2) {
    const auto row = input_row(&want_z2[env * kLatent], &proprio[env * kProprio], phase2[env], 5,
                               &pyramid.normalizer);
    const float* out = pyramid.d2.forward(row.data(), 1);
    for (int c = 0; c < kLatent; ++c) want_z1[env * kLatent + c] = out[c];
  }
  for (int env : all) {
    const auto row = input_row(&want_z1[env * kLatent], &proprio[env * kProprio], 0, 0, nullptr);
    const float* out = pyramid.d1.forward(row.data(), 1);
    for (int c = 0; c < kAction; ++c) want_z0[env * kAction + c] = out[c];
  }

  const LevelRequest requests[] = {
      {at_z3, z3.data(), phase3.data(), residual2.data(), z2.data()},
      {at_z2, z2.data(), phase2.data(), nullptr, z1.data()},
      {all, z1.data(), nullptr, nullptr, z0.data()},
  };
  pass.run(proprio.data(), requests);
  for (size_t i = 0; i < z2.size(); ++i) EXPECT_NEAR(z2[i], want_z2[i], 1e-5) << "z2 " << i;
  for (size_t i = 0; i < z1.size(); ++i) EXPECT_NEAR(z1[i], want_z1[i], 1e-5) << "z1 " << i;
  for (size_t i = 0; i < z0.size(); ++i) EXPECT_NEAR(z0[i], want_z0[i], 1e-5) << "z0 " << i;
  // Envs off a boundary keep their held commands bit for bit.
  const std::vector<float> held_z2 = random_floats(kEnvs * kLatent, 8);
  for (int env : {2, 5, 7}) EXPECT_EQ(z2[env * kLatent], held_z2[env * kLatent]);
}

TEST(LevelPass, IdleLevelsAndBadInputs) {
  Pyramid pyramid;
  LevelPass pass({{&pyramid.d2, kLatent, 5, nullptr}, {&pyramid.d1, kLatent, 0, nullptr}},
                 kProprio);
  const std::vector<float> proprio = random_floats(kEnvs * kProprio, 10);
  std::vector<float> z2 = random_floats(kEnvs * kLatent, 11), z1(kEnvs * kLatent, 3.0f),
                     z0(kEnvs * kAction, 0.0f);
  std::vector<int> phase(kEnvs, 7);  // invalid for 5 phases
  const std::vector<int> none, one = {2};
  const LevelRequest idle[] = {{none, z2.data(), phase.data(), nullptr, z1.data()},
                               {one, z1.data(), nullptr, nullptr, z0.data()}};
  pass.run(proprio.data(), idle);
  EXPECT_EQ(z1, std::vector<float>(kEnvs * kLatent, 3.0f));
  EXPECT_NE(z0[2 * kAction], 0.0f);
  EXPECT_EQ(z0[0], 0.0f);
  const LevelRequest bad[] = {{one, z2.data(), phase.data(), nullptr, z1.data()},
                              {one, z1.data(), nullptr, nullptr, z0.data()}};
  EXPECT_THROW(pass.run(proprio.data(), bad), std::out_of_range);
  EXPECT_THROW(pass.run(proprio.data(), std::span<const LevelRequest>(bad, 1)),
               std::invalid_argument);
  EXPECT_THROW(LevelPass({{&pyramid.d2, kLatent, 4, nullptr}}, kProprio), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::nn
