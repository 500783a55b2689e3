// Latent traversal (pyramid/latent_traversal.hpp) over the seeded three-level pyramid of the
// interface tests: offsets evenly over [-R, R]; every coordinate the decoder reads moves the body
// and one whose decoder inputs are zeroed has effect exactly 0 and ranks last; the ranking sorts
// the effects; the participation ratio lies in [1, latent_dim]; the same call gives the same
// result; a recording holds the top coordinates' cells.
#include "pyramid/latent_traversal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "../support/temp_files.hpp"
#include "engine/trajectory.hpp"
#include "interface_scene.hpp"
#include "probe_rollouts.hpp"

namespace mpyr::pyramid {
namespace {

using probe_testing::calm;

TraversalConfig config_of(int level) {
  TraversalConfig config;
  config.level = level;
  config.clip = 1;
  config.values = 5;
  config.range = 2.0;
  return config;
}

TEST(LatentTraversal, ACoordinateTheDecoderIgnoresHasNoEffectAndRanksLast) {
  Scene s;
  calm(s.pyramid);  // rollouts that stay on their feet: no cell diverges
  constexpr int kIgnored = 7;
  nn::Mlp<float>& decoder = s.pyramid.level(2).decoder();  // input [z2 (32) | s^p | phase]
  const int out = decoder.layer_out(0);
  std::fill_n(decoder.weight(0) + kIgnored * out, out, 0.0f);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const TraversalResult r =
      traverse_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config_of(2));
  EXPECT_EQ(r.steps, 5);  // H_2
  ASSERT_EQ(r.offsets.size(), 5u);
  EXPECT_DOUBLE_EQ(r.offsets.front(), -2.0);
  EXPECT_DOUBLE_EQ(r.offsets[2], 0.0);
  EXPECT_DOUBLE_EQ(r.offsets.back(), 2.0);
  ASSERT_EQ(r.effect_m.size(), 32u);
  EXPECT_EQ(r.effect_m[kIgnored], 0.0);
  EXPECT_EQ(r.ranking.back(), kIgnored);
  for (int k = 0; k < 32; ++k)
    if (k != kIgnored) {
      EXPECT_GT(r.effect_m[static_cast<size_t>(k)], 0.0) << "coordinate " << k;
    }
  for (size_t i = 1; i < r.ranking.size(); ++i)
    EXPECT_GE(r.effect_m[static_cast<size_t>(r.ranking[i - 1])],
              r.effect_m[static_cast<size_t>(r.ranking[i])]);
  std::vector<int> sorted = r.ranking;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < 32; ++k) EXPECT_EQ(sorted[static_cast<size_t>(k)], k);
  EXPECT_GE(r.participation_ratio, 1.0);
  EXPECT_LE(r.participation_ratio, 31.0 + 1e-9);  // 31 coordinates matter at most
  for (const double sigma : r.prior_std) EXPECT_GT(sigma, 0.0);
  EXPECT_EQ(r.diverged, 0);
}

// The seeded decoders undamped swing the joints hard; with the engine's speed bound lowered to
// 100 rad/s their lanes are flagged as diverged within a few steps (at the default 1000 rad/s the
// adaptive substeps hold them). Those cells (restarted at the clip's start by the env) are counted
// and left out of the effects, so a coordinate whose cells all diverged shows no effect instead of
// the restart's jump.
TEST(LatentTraversal, DivergedCellsAreCountedAndLeftOut) {
  Scene s;
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  rl::HumanoidEnvConfig strict;
  strict.physics.max_angular_speed = 100.0;
  const TraversalResult wild = traverse_latents(s.model, motions, strict, s.pyramid, config_of(2));
  EXPECT_GT(wild.diverged, 0);
  for (const double e : wild.effect_m) EXPECT_TRUE(std::isfinite(e));
  calm(s.pyramid);
  const TraversalResult calm_result = traverse_latents(s.model, motions, strict, s.pyramid, config_of(2));
  EXPECT_EQ(calm_result.diverged, 0);
}

TEST(LatentTraversal, IsDeterministicAndRecordsTheTopCells) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const std::string path = mpyr::testing::temp_path("latent_traversal", "top.traj");
  const TraversalResult a =
      traverse_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config_of(3), path, 2);
  const TraversalResult b =
      traverse_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config_of(3));
  EXPECT_EQ(a.effect_m, b.effect_m);
  EXPECT_EQ(a.ranking, b.ranking);
  EXPECT_EQ(a.steps, 10);
  const engine::Trajectory trajectory = engine::read_trajectory(path);
  EXPECT_EQ(trajectory.env_count, 2 * 5);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace mpyr::pyramid
