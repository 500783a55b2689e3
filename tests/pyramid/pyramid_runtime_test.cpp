// The fused runtime against a per-env recursive unfolding (each env's own chain of decoders, one
// row at a time): the same actions bit for bit, with envs at mixed phases after resets, and every
// level refreshing exactly at its boundaries.
#include "pyramid/pyramid_runtime.hpp"

#include <algorithm>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "nn/random.hpp"
#include "pyramid/level_controller.hpp"

namespace mpyr::pyramid {
namespace {

constexpr int kEnvs = 11, kProprio = 6, kLatent = 4, kActions = 5;

LevelSpec spec_of(int level) {
  LevelSpec spec;
  spec.level = level;
  spec.horizon = level == 1 ? 1 : level == 2 ? 5 : 10;
  spec.phases = level == 1 ? 0 : level == 2 ? 5 : 2;
  spec.latent_dim = kLatent;
  spec.output_dim = level == 1 ? kActions : kLatent;
  spec.proprio_dim = kProprio;
  spec.goal_dim = kReferenceColumns;
  return spec;
}

PyramidModel three_levels() {
  PyramidModel model;
  nn::Random random(9);
  std::vector<float> rows(40 * (kProprio + kReferenceColumns));
  for (float& v : rows) v = static_cast<float>(random.normal());
  for (int l = 1; l <= 3; ++l) {
    LatentLevel level(spec_of(l), LevelSizes{{8}, {8}, {16, 12}});
    level.init(static_cast<uint64_t>(l));
    level.update_statistics(rows.data(), 40);
    model.add_level(std::move(level));
  }
  return model;
}

// One env's recursive unfolding: z3 held for 10 steps, z2 from D3 every 5, z1 from D2 every step.
struct EnvChain {
  std::vector<float> z3, z2, z1;
  int step = 0;  // in the current z3 block
};

std::vector<float> decode_row(LatentLevel& level, const float* latent, const float* proprio,
                              int phase) {
  const LevelSpec& s = level.spec();
  std::vector<float> row(latent, latent + s.latent_dim);
  std::vector<float> p(proprio, proprio + s.proprio_dim);
  level.proprio_normalizer().normalize(p.data(), p.data(), 1);
  row.insert(row.end(), p.begin(), p.end());
  for (int k = 0; k < s.phases; ++k) row.push_back(k == phase ? 1.0f : 0.0f);
  const float* out = level.decoder().infer(row.data(), 1);
  return std::vector<float>(out, out + s.output_dim);
}

TEST(PyramidRuntime, EqualsPerEnvRecursiveUnfoldingBitForBit) {
  PyramidModel model = three_levels();
  PyramidRuntime runtime(model, 3, kEnvs);
  std::vector<EnvChain> chains(kEnvs);
  nn::Random random(4);
  std::vector<float> proprio(kEnvs * kProprio), actions(kEnvs * kActions), latents(kEnvs * kLatent);
  std::vector<int> z3_refreshes(kEnvs, 0);
  for (int t = 0; t < 37; ++t) {
    // resets at mixed times put envs out of phase
    std::vector<uint8_t> started(kEnvs, 0);
    for (int e = 0; e < kEnvs; ++e) started[e] = t > 0 && (t * 7 + e * 3) % 13 == 0;
    runtime.begin_episodes(started.data());
    for (int e = 0; e < kEnvs; ++e)
      if (started[e]) chains[e].step = 0;
    for (float& v : proprio) v = static_cast<float>(random.normal());
    for (int e = 0; e < kEnvs; ++e) {
      const bool boundary = runtime.top_boundary()[e] != 0;
      ASSERT_EQ(boundary, chains[e].step == 0) << "env " << e << " step " << t;
      if (!boundary) continue;
      chains[e].z3.resize(kLatent);
      for (float& v : chains[e].z3) v = static_cast<float>(random.normal());
      std::memcpy(runtime.top_latents() + e * kLatent, chains[e].z3.data(),
                  sizeof(float) * kLatent);
      ++z3_refreshes[e];
    }
    runtime.step(proprio.data(), actions.data());
    for (int e = 0; e < kEnvs; ++e) {
      EnvChain& c = chains[e];
      const float* p = proprio.data() + e * kProprio;
      if (c.step % 5 == 0) c.z2 = decode_row(model.level(3), c.z3.data(), p, c.step / 5);
      c.z1 = decode_row(model.level(2), c.z2.data(), p, c.step % 5);
      const std::vector<float> want = decode_row(model.level(1), c.z1.data(), p, 0);
      for (int u = 0; u < kActions; ++u)
        EXPECT_EQ(actions[e * kActions + u], want[u]) << "env " << e << " t " << t;
      for (int j = 0; j < kLatent; ++j) {
        EXPECT_EQ(runtime.latents(2)[e * kLatent + j], c.z2[j]);
        EXPECT_EQ(runtime.latents(1)[e * kLatent + j], c.z1[j]);
      }
      c.step = (c.step + 1) % 10;
    }
  }
  for (int e = 0; e < kEnvs; ++e) EXPECT_GE(z3_refreshes[e], 4) << "env " << e;
}

TEST(PyramidRuntime, RunsOnlyTheDecodersDueThisStep) {
  PyramidModel model = three_levels();
  PyramidRuntime runtime(model, 3, kEnvs);
  std::vector<float> proprio(kEnvs * kProprio, 0.1f), actions(kEnvs * kActions);
  std::vector<uint8_t> started(kEnvs, 0);
  for (int t = 0; t < 10; ++t) {
    if (t == 3) {
      started[2] = 1;  // env 2 restarts its blocks at step 3
      runtime.begin_episodes(started.data());
    }
    runtime.step(proprio.data(), actions.data());
    EXPECT_EQ(runtime.decoded_envs(1).size(), static_cast<size_t>(kEnvs));
    EXPECT_EQ(runtime.decoded_envs(2).size(),
              static_cast<size_t>(kEnvs));  // D2 every step (H1 = 1)
    std::vector<int> want3;                 // D3 at the z2 boundaries: block steps 0 and 5
    for (int e = 0; e < kEnvs; ++e) {
      const int k = e == 2 && t >= 3 ? t - 3 : t;
      if (k % 5 == 0) want3.push_back(e);
    }
    const auto got = runtime.decoded_envs(3);
    EXPECT_EQ(std::vector<int>(got.begin(), got.end()), want3) << "step " << t;
  }
}

TEST(PyramidRuntime, RefusesLevelsThatDoNotStack) {
  PyramidModel model;
  model.add_level(LatentLevel(spec_of(1), LevelSizes{{8}, {8}, {8}}));
  LevelSpec bad = spec_of(2);
  bad.output_dim = kLatent + 1;
  model.add_level(LatentLevel(bad, LevelSizes{{8}, {8}, {8}}));
  EXPECT_THROW(PyramidRuntime(model, 2, 4), std::invalid_argument);
  EXPECT_THROW(PyramidRuntime(model, 3, 4), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::pyramid

namespace mpyr::pyramid {
namespace {

// A seeded level 1 (358 + 576 -> 32 -> 69) with statistics of `envs` random observations, and
// what its decoder gives for given latents on those observations' normalised proprioception.
struct Level1Case {
  Level1Case(int seed, int envs) : envs(envs) {
    LatentLevel level(spec, LevelSizes{{32}, {32}, {48}});
    level.init(static_cast<uint64_t>(seed));
    obs.resize(static_cast<size_t>(envs) * width);
    nn::Random random(static_cast<uint64_t>(seed) + 3);
    for (float& v : obs) v = static_cast<float>(random.normal());
    level.update_statistics(obs.data(), envs);
    model.add_level(std::move(level));
    normalized.resize(obs.size());
    model.level(1).normalizer().normalize(obs.data(), normalized.data(), envs);
  }
  // The Gaussian head's means, then D1 on [mean, normalised s^p] row by row.
  std::vector<float> decode(const float* heads) {
    LatentLevel& l = model.level(1);
    std::vector<float> mean(static_cast<size_t>(envs) * 32), log_std(mean.size());
    split_gaussian_head(l.spec(), heads, envs, mean.data(), log_std.data());
    std::vector<float> rows;
    for (int e = 0; e < envs; ++e) {
      rows.insert(rows.end(), mean.begin() + e * 32, mean.begin() + (e + 1) * 32);
      rows.insert(rows.end(), normalized.begin() + e * width,
                  normalized.begin() + e * width + spec.proprio_dim);
    }
    const float* direct = l.decoder().infer(rows.data(), envs);
    return std::vector<float>(direct, direct + envs * 69);
  }
  std::vector<float> act(LatentChoice choice) {
    LevelController controller(model, 1, choice);
    std::vector<float> actions(static_cast<size_t>(envs) * 69);
    controller.act(obs.data(), envs, actions.data());
    return actions;
  }

  LevelSpec spec;
  int envs, width = spec.encoder_input();
  PyramidModel model;
  std::vector<float> obs, normalized;
};

// The tracking latent controller of level 1 through the runtime decodes exactly what a direct
// encoder-mean -> D1 chain on the level's normalised observation gives (the distillation's path).
TEST(LevelController, Level1MeanEqualsTheDirectChain) {
  Level1Case c(5, 7);
  const std::vector<float> want = c.decode(c.model.level(1).encoder().infer(c.normalized.data(), c.envs));
  EXPECT_EQ(c.act(LatentChoice::EncoderMean), want);
}

// With the prior's mean (eval tracking --latent prior) the controller decodes mu_1(s^p): the
// prior on the proprioception alone, no reference, and no noise, for every env (not only the
// first: the prior's rows once went in at the encoder input's stride).
TEST(LevelController, Level1PriorMeanEqualsTheDirectPriorChain) {
  Level1Case c(6, 5);
  LatentLevel& l = c.model.level(1);
  std::vector<float> proprio(static_cast<size_t>(c.envs) * c.spec.proprio_dim);
  for (int e = 0; e < c.envs; ++e)
    std::copy(c.obs.begin() + e * c.width, c.obs.begin() + e * c.width + c.spec.proprio_dim,
              proprio.begin() + e * c.spec.proprio_dim);
  l.proprio_normalizer().normalize(proprio.data(), proprio.data(), c.envs);
  const std::vector<float> want = c.decode(l.prior().infer(proprio.data(), c.envs));
  EXPECT_EQ(c.act(LatentChoice::PriorMean), want);
  // ... which is not what the encoder's mean decodes to.
  EXPECT_NE(c.act(LatentChoice::EncoderMean), want);
}

}  // namespace
}  // namespace mpyr::pyramid
