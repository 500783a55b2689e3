// Mixture of Interfaces (pyramid/mixture_interface.hpp) on the bundled humanoid with a speed task
// and a seeded three-level pyramid: a choice held at one level is that level's fixed interface bit
// for bit (whatever the other blocks hold); envs of different levels in one batch each follow their
// own level's fixed interface; each option lasts its level's horizon (1, 5, 10) unless the episode
// ends; a checkpoint inside an option continues bit for bit; a choice that is no level is refused.
#include "pyramid/mixture_interface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "engine/batch_state.hpp"
#include "interface_scene.hpp"
#include "nn/random.hpp"

namespace mpyr::pyramid {
namespace {

constexpr int kWidth = 3 * 32 + 1;  // [dz1 | dz2 | dz3 | choice]
constexpr int kHorizon[4] = {0, 1, 5, 10};

// Residuals of step t for one block: seeded, small.
std::vector<float> residuals(int t) {
  nn::Random random(500 + static_cast<uint64_t>(t));
  std::vector<float> dz(static_cast<size_t>(kEnvs) * 32);
  for (float& v : dz) v = 0.5f * static_cast<float>(random.normal());
  return dz;
}

// Mixture rows of step t: env e chooses level_of(e); its block holds residuals(t), the other
// blocks hold `other` (no effect expected).
template <class LevelOf>
std::vector<float> mixture_rows(int t, LevelOf level_of, float other = 1e3f) {
  const std::vector<float> dz = residuals(t);
  std::vector<float> rows(static_cast<size_t>(kEnvs) * kWidth, other);
  for (int e = 0; e < kEnvs; ++e) {
    const int level = level_of(e);
    for (int j = 0; j < 32; ++j)
      rows[static_cast<size_t>(e) * kWidth + (level - 1) * 32 + j] =
          dz[static_cast<size_t>(e) * 32 + j];
    rows[static_cast<size_t>(e) * kWidth + 96] = static_cast<float>(level - 1);
  }
  return rows;
}

TEST(MixtureInterface, AChoiceHeldAtOneLevelIsThatFixedInterfaceBitForBit) {
  for (const int level : {1, 2, 3}) {
    Scene s;
    auto fixed = s.env(level);
    auto mixture = s.mixture_env();
    fixed->reset(6);
    mixture->reset(6);
    for (int t = 0; t < 40; ++t) {
      const std::vector<float> dz = residuals(t);
      fixed->step(dz.data());
      mixture->step(mixture_rows(t, [&](int) { return level; }).data());
      ASSERT_EQ(engine::batch_state_hash(fixed->state()),
                engine::batch_state_hash(mixture->state()))
          << "level " << level << " step " << t;
    }
  }
}

// The decoders then run over other subsets of rows than in the fixed runs, and a row's f32 GEMM
// result may differ in its last bits with the row count (docs/nn.md, "Determinism": oneDNN's
// sgemm switches kernels for few rows). Measured before the adaptive substeps: bit-identical
// except one falling env, where 7e-9 at step 3 grew to 1e-4 by step 5 through the contacts; since
// then bit-identical here. So this compares the decoded z1 to
// 1e-2 (relative) over the first 10 steps; another level's path differs by O(0.1 - 1).
TEST(MixtureInterface, EnvsOfDifferentLevelsInOneBatchEachFollowTheirOwnLevel) {
  Scene s;
  const auto level_of = [](int e) { return e % 3 + 1; };
  std::shared_ptr<MixtureInterface> mixture_interface;
  auto mixture = s.mixture_env(&mixture_interface);
  mixture->reset(8);
  std::vector<std::unique_ptr<rl::HumanoidEnv>> fixed;
  std::vector<std::shared_ptr<LatentInterface>> fixed_interfaces(3);
  for (const int level : {1, 2, 3}) {
    fixed.push_back(s.env(level, &fixed_interfaces[static_cast<size_t>(level - 1)]));
    fixed.back()->reset(8);
  }
  double worst = 0.0, other_level = 0.0;
  for (int t = 0; t < 10; ++t) {
    mixture->step(mixture_rows(t, level_of).data());
    const std::vector<float> dz = residuals(t);
    for (auto& env : fixed) env->step(dz.data());
    for (int e = 0; e < kEnvs; ++e) {
      const float* mine = mixture_interface->latents(1) + e * 32;
      const LatentInterface& own = *fixed_interfaces[static_cast<size_t>(level_of(e) - 1)];
      // a fixed level-l interface's z1: its own latents at level 1, else the runtime's decoded z1
      const float* theirs = own.decoded_latents(1) + e * 32;
      for (int j = 0; j < 32; ++j) {
        const double error =
            std::fabs(static_cast<double>(mine[j]) - theirs[j]) / (1.0 + std::fabs(theirs[j]));
        worst = std::max(worst, error);
        ASSERT_LT(error, 1e-2) << "env " << e << " (level " << level_of(e) << ") step " << t
                               << " z1[" << j << "]";
        const float* another =
            fixed_interfaces[static_cast<size_t>(level_of(e) % 3)]->decoded_latents(1) + e * 32;
        other_level = std::max(other_level, std::fabs(static_cast<double>(mine[j]) - another[j]) /
                                                (1.0 + std::fabs(another[j])));
      }
    }
  }
  // Bit-identical since the engine's adaptive substeps (the falling env now takes another path);
  // the tolerance stays for the GEMM kernels' row-count dependence on other CPUs.
  std::printf("worst relative z1 difference %.3g\n", worst);
  EXPECT_GT(other_level, 0.1) << "another level's path is as close: the comparison cannot fail";
}

TEST(MixtureInterface, EachOptionLastsItsLevelsHorizonUnlessTheEpisodeEnds) {
  Scene s;
  std::shared_ptr<MixtureInterface> interface;
  auto env = s.mixture_env(&interface);
  rl::VecEnvStep step = env->reset(3);
  std::vector<int> decisions(kEnvs, 0), remaining(kEnvs, 0), level(kEnvs, 0);
  std::vector<int64_t> started(4, 0);
  int ends = 0;
  for (int t = 0; t < 80; ++t) {
    for (int e = 0; e < kEnvs; ++e) {
      ASSERT_EQ(step.decision_mask[e] != 0, remaining[e] == 0) << "env " << e << " step " << t;
      if (remaining[e] == 0) {  // a new option: the level cycles with the env's decision count
        level[e] = (decisions[e] + e) % 3 + 1;
        remaining[e] = kHorizon[level[e]];
        decisions[e] += 1;
        started[level[e]] += 1;
      }
    }
    step = env->step(mixture_rows(t, [&](int e) { return level[e]; }).data());
    for (int e = 0; e < kEnvs; ++e) {
      ASSERT_EQ(interface->option_level(e), level[e]) << "env " << e << " step " << t;
      const bool ended = step.terminated[e] || step.truncated[e];
      remaining[e] = ended ? 0 : remaining[e] - 1;
      ends += ended;
    }
  }
  EXPECT_GT(ends, 0) << "no episode ended: the restart inside an option went untested";
  for (int l = 1; l <= 3; ++l)
    EXPECT_EQ(interface->options_started()[l], started[l]) << "level " << l;
}

TEST(MixtureInterface, ACheckpointInsideAnOptionContinuesBitForBit) {
  Scene s;
  const auto level_of = [](int e) { return 3 - e % 3; };
  auto a = s.mixture_env(), b = s.mixture_env();
  a->reset(4);
  b->reset(9);  // another start, so only load() can make b continue a
  for (int t = 0; t < 7; ++t) a->step(mixture_rows(t, level_of).data());
  nn::Checkpoint checkpoint;
  a->save(checkpoint, "env");
  b->load(checkpoint, "env");
  for (int t = 7; t < 30; ++t) {
    // the choice now depends on t, so the options restart at other levels after the checkpoint
    const std::vector<float> rows = mixture_rows(t, [&](int e) { return (e + t) % 3 + 1; });
    const rl::VecEnvStep sa = a->step(rows.data());
    const rl::VecEnvStep sb = b->step(rows.data());
    ASSERT_EQ(engine::batch_state_hash(a->state()), engine::batch_state_hash(b->state()))
        << "step " << t;
    for (int e = 0; e < kEnvs; ++e) ASSERT_EQ(sa.decision_mask[e], sb.decision_mask[e]);
  }
}

TEST(MixtureInterface, AChoiceThatIsNoLevelIsRefused) {
  Scene s;
  for (const float bad : {3.0f, -1.0f, 0.5f}) {
    auto env = s.mixture_env();
    env->reset(1);
    std::vector<float> rows = mixture_rows(0, [](int) { return 1; });
    rows[static_cast<size_t>(5) * kWidth + 96] = bad;
    EXPECT_THROW(env->step(rows.data()), std::invalid_argument) << "choice " << bad;
  }
}

}  // namespace
}  // namespace mpyr::pyramid
