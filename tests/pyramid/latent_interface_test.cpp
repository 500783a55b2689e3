// The fixed latent interfaces (pyramid/latent_interface.hpp) and the Residual Interfaces
// (pyramid/residual_interface.hpp) on the bundled humanoid with a speed task and a seeded
// three-level pyramid. Fixed: decisions exactly at the level's boundaries (every H_l steps of an
// episode, and at each episode start), held in between whatever the policy writes, z = prior mean
// + residual against the prior network run by hand, and a checkpoint taken in the middle of a
// block continues bit for bit. Residual: with zero lower residuals it is the z3 interface bit for
// bit; its columns in effect are dz1 always, dz2 every 5 and dz3 every 10 steps; a residual is
// added to the decoded latent; a held residual ignores what the policy writes between its
// boundaries; a mid-block checkpoint continues bit for bit.
#include "pyramid/latent_interface.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include "interface_scene.hpp"
#include "engine/batch_state.hpp"
#include "nn/random.hpp"

namespace mpyr::pyramid {
namespace {

// Residuals of step t: seeded, small.
std::vector<float> residuals(int t, float scale = 0.5f) {
  nn::Random random(100 + static_cast<uint64_t>(t));
  std::vector<float> dz(static_cast<size_t>(kEnvs) * 32);
  for (float& v : dz) v = scale * static_cast<float>(random.normal());
  return dz;
}

TEST(LatentInterface, DecidesExactlyAtTheLevelsBoundariesAndEpisodeStarts) {
  for (const int level : {1, 2, 3}) {
    Scene s;
    auto env = s.env(level);
    const int h = level == 1 ? 1 : level == 2 ? 5 : 10;
    rl::VecEnvStep step = env->reset(3);
    std::vector<int> since_start(kEnvs, 0);
    int ends = 0;
    for (int t = 0; t < 60; ++t) {
      for (int e = 0; e < kEnvs; ++e)
        ASSERT_EQ(step.decision_mask[e] != 0, since_start[e] % h == 0)
            << "level " << level << " env " << e << " step " << t;
      const std::vector<float> dz = residuals(t);
      step = env->step(dz.data());
      for (int e = 0; e < kEnvs; ++e) {
        const bool ended = step.terminated[e] || step.truncated[e];
        since_start[e] = ended ? 0 : since_start[e] + 1;
        ends += ended;
      }
    }
    if (level == 3) {
      EXPECT_GT(ends, 0) << "no episode ended: the restart case went untested";
    }
  }
}

TEST(LatentInterface, HoldsTheDecisionBetweenBoundariesWhateverThePolicyWrites) {
  Scene s;
  uint64_t hashes[2];
  for (int run = 0; run < 2; ++run) {
    auto env = s.env(3);
    rl::VecEnvStep step = env->reset(5);
    for (int t = 0; t < 40; ++t) {
      std::vector<float> dz = residuals(t);
      for (int e = 0; e < kEnvs; ++e)  // rows of envs that do not decide: garbage in run 1
        if (!step.decision_mask[e] && run == 1)
          for (int j = 0; j < 32; ++j) dz[static_cast<size_t>(e) * 32 + j] = 1e3f;
      step = env->step(dz.data());
    }
    hashes[run] = engine::batch_state_hash(env->state());
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST(LatentInterface, LatentIsThePriorMeanPlusTheResidual) {
  Scene s;
  std::shared_ptr<LatentInterface> interface;
  auto env = s.env(2, &interface);
  const rl::VecEnvStep step = env->reset(2);
  std::vector<float> proprio(static_cast<size_t>(kEnvs) * 358);
  for (int e = 0; e < kEnvs; ++e)
    std::memcpy(proprio.data() + static_cast<size_t>(e) * 358,
                step.observations.data() + static_cast<size_t>(e) * env->obs_dim(),
                sizeof(float) * 358);
  LatentLevel& level2 = s.pyramid.level(2);
  level2.proprio_normalizer().normalize(proprio.data(), proprio.data(), kEnvs);
  const float* heads = level2.prior().infer(proprio.data(), kEnvs);
  std::vector<float> mean(heads, heads + static_cast<size_t>(kEnvs) * 64);
  const std::vector<float> dz = residuals(0);
  env->step(dz.data());
  for (int e = 0; e < kEnvs; ++e)
    for (int j = 0; j < 32; ++j)
      ASSERT_EQ(interface->latents()[e * 32 + j],
                mean[static_cast<size_t>(e) * 64 + j] + dz[e * 32 + j])
          << "env " << e << " coordinate " << j;
}

TEST(LatentInterface, ACheckpointInTheMiddleOfABlockContinuesBitForBit) {
  Scene s;
  auto a = s.env(3), b = s.env(3);
  a->reset(4);
  b->reset(9);  // another start, so only load() can make b continue a
  for (int t = 0; t < 7; ++t) a->step(residuals(t).data());
  nn::Checkpoint checkpoint;
  a->save(checkpoint, "env");
  b->load(checkpoint, "env");
  for (int t = 7; t < 30; ++t) {
    const std::vector<float> dz = residuals(t);
    const rl::VecEnvStep sa = a->step(dz.data());
    const rl::VecEnvStep sb = b->step(dz.data());
    ASSERT_EQ(engine::batch_state_hash(a->state()), engine::batch_state_hash(b->state()))
        << "step " << t;
    for (int e = 0; e < kEnvs; ++e) ASSERT_EQ(sa.decision_mask[e], sb.decision_mask[e]);
  }
}

// Residual decisions [dz3 | dz2 | dz1] of step t: dz3 from residuals(t), the others scaled.
std::vector<float> cascade(int t, float lower_scale) {
  const std::vector<float> top = residuals(t), two = residuals(t + 1000), one = residuals(t + 2000);
  std::vector<float> row(static_cast<size_t>(kEnvs) * 96);
  for (int e = 0; e < kEnvs; ++e)
    for (int j = 0; j < 32; ++j) {
      row[static_cast<size_t>(e) * 96 + j] = top[static_cast<size_t>(e) * 32 + j];
      row[static_cast<size_t>(e) * 96 + 32 + j] =
          lower_scale * two[static_cast<size_t>(e) * 32 + j];
      row[static_cast<size_t>(e) * 96 + 64 + j] =
          lower_scale * one[static_cast<size_t>(e) * 32 + j];
    }
  return row;
}

TEST(ResidualInterface, WithZeroLowerResidualsItIsTheZ3InterfaceBitForBit) {
  Scene s;
  auto fixed = s.env(3);
  auto residual = s.residual_env();
  rl::VecEnvStep a = fixed->reset(6);
  rl::VecEnvStep b = residual->reset(6);
  for (int t = 0; t < 40; ++t) {
    const std::vector<float> dz3 = residuals(t), row = cascade(t, 0.0f);
    a = fixed->step(dz3.data());
    b = residual->step(row.data());
    ASSERT_EQ(engine::batch_state_hash(fixed->state()), engine::batch_state_hash(residual->state()))
        << "step " << t;
  }
}

TEST(ResidualInterface, ColumnsInEffectFollowEachLevelsBoundaries) {
  Scene s;
  auto env = s.residual_env();
  rl::VecEnvStep step = env->reset(2);
  std::vector<int> since_start(kEnvs, 0);
  for (int t = 0; t < 40; ++t) {
    ASSERT_EQ(step.decision_columns.size(), static_cast<size_t>(kEnvs) * 96);
    for (int e = 0; e < kEnvs; ++e) {
      ASSERT_TRUE(step.decision_mask[e]);
      const uint8_t* c = step.decision_columns.data() + static_cast<size_t>(e) * 96;
      EXPECT_EQ(c[0] != 0, since_start[e] % 10 == 0) << "dz3, env " << e << " step " << t;
      EXPECT_EQ(c[32] != 0, since_start[e] % 5 == 0) << "dz2, env " << e << " step " << t;
      EXPECT_EQ(c[64], 1) << "dz1, env " << e << " step " << t;
    }
    const std::vector<float> row = cascade(t, 0.3f);
    step = env->step(row.data());
    for (int e = 0; e < kEnvs; ++e)
      since_start[e] = step.terminated[e] || step.truncated[e] ? 0 : since_start[e] + 1;
  }
}

TEST(ResidualInterface, AResidualIsAddedToTheDecodedLatent) {
  // the first step from the same state: z2 and z1 differ from the zero-residual run by dz2, dz1
  Scene s;
  std::shared_ptr<ResidualInterface> zero, with;
  auto a = s.residual_env(&zero);
  auto b = s.residual_env(&with);
  a->reset(3);
  b->reset(3);
  const std::vector<float> plain = cascade(0, 0.0f), refined = cascade(0, 0.3f);
  a->step(plain.data());
  b->step(refined.data());
  for (int e = 0; e < kEnvs; ++e)
    for (int j = 0; j < 32; ++j) {
      const size_t i = static_cast<size_t>(e) * 32 + j, r = static_cast<size_t>(e) * 96;
      ASSERT_NEAR(with->latents(2)[i] - zero->latents(2)[i], refined[r + 32 + j], 1e-5);
      ASSERT_EQ(with->latents(3)[i], zero->latents(3)[i]);
    }
}

TEST(ResidualInterface, HeldResidualsIgnoreThePolicyBetweenBoundariesAndResumeBitForBit) {
  Scene s;
  uint64_t hashes[2];
  for (int run = 0; run < 2; ++run) {
    auto env = s.residual_env();
    rl::VecEnvStep step = env->reset(5);
    for (int t = 0; t < 30; ++t) {
      std::vector<float> row = cascade(t, 0.3f);
      for (int e = 0; e < kEnvs; ++e)  // run 1: garbage wherever a column is not in effect
        for (int j = 0; j < 96; ++j)
          if (run == 1 && !step.decision_columns[static_cast<size_t>(e) * 96 + j])
            row[static_cast<size_t>(e) * 96 + j] = 1e3f;
      step = env->step(row.data());
    }
    hashes[run] = engine::batch_state_hash(env->state());
  }
  EXPECT_EQ(hashes[0], hashes[1]);

  auto a = s.residual_env(), b = s.residual_env();
  a->reset(4);
  b->reset(8);
  for (int t = 0; t < 7; ++t) a->step(cascade(t, 0.3f).data());
  nn::Checkpoint checkpoint;
  a->save(checkpoint, "env");
  b->load(checkpoint, "env");
  for (int t = 7; t < 25; ++t) {
    const std::vector<float> row = cascade(t, 0.3f);
    const rl::VecEnvStep sa = a->step(row.data());
    const rl::VecEnvStep sb = b->step(row.data());
    ASSERT_EQ(engine::batch_state_hash(a->state()), engine::batch_state_hash(b->state()))
        << "step " << t;
    ASSERT_TRUE(std::equal(sa.decision_columns.begin(), sa.decision_columns.end(),
                           sb.decision_columns.begin()));
  }
}

}  // namespace
}  // namespace mpyr::pyramid
