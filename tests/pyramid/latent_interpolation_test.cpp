// Latent interpolation (pyramid/latent_interpolation.hpp) over the seeded pyramid of the
// interface tests: alpha 0 is the tracking latent controller of clip A to the bit (levels 1-3,
// and a level whose goal is future frames), alpha 1 a rollout tracking clip B re-anchored onto
// A's start (each against a batch of as many envs: tests/pyramid/probe_rollouts.hpp); the same call
// gives the same result; features are finite and the rank correlations lie in [-1, 1]; bad clips,
// alphas and levels are refused with messages naming them.
#include "pyramid/latent_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../support/temp_files.hpp"
#include "engine/trajectory.hpp"
#include "interface_scene.hpp"
#include "probe_rollouts.hpp"

namespace mpyr::pyramid {
namespace {

using namespace probe_testing;

constexpr int kClipA = 1, kClipB = 4;

InterpolationConfig config_of(int level, const humanoid::MotionLibrary& motions) {
  InterpolationConfig config;
  config.level = level;
  config.clips = motions.clip(kClipA).name + "," + motions.clip(kClipB).name;
  config.alphas = {0.0, 0.5, 1.0};
  config.steps = 12;
  return config;
}

// Levels 1 and 2, level 2's goal the reference frames 2 and 5 steps ahead (as the committed
// pyramid's higher levels read future frames); untrained normalisers.
PyramidModel future_goal_pyramid() {
  PyramidModel pyramid;
  for (int l = 1; l <= 2; ++l) {
    LevelSpec spec = spec_of(l);
    if (l == 2) {
      spec.goal_offsets = {2, 5};
      spec.goal_dim = 2 * kReferenceColumns;
    }
    LatentLevel level(spec, LevelSizes{{32}, {32}, {48}});
    level.init(static_cast<uint64_t>(20 + l));
    pyramid.add_level(std::move(level));
  }
  calm(pyramid);
  return pyramid;
}

std::string refusal(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> m,
                    PyramidModel& pyramid, const InterpolationConfig& config) {
  try {
    interpolate_latents(model, m, rl::HumanoidEnvConfig{}, pyramid, config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(LatentInterpolation, AlphaZeroIsTheTrackingControllerOfClipA) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  for (int level = 1; level <= 3; ++level) {
    const InterpolationResult r = interpolate_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                      s.pyramid, config_of(level, *motions));
    ASSERT_EQ(r.rollouts.size(), 3u);
    EXPECT_EQ(r.rollouts[0].positions,
              controller_rollout(s.model, s.pyramid, motions, level, kClipA, 12, 3)[0])
        << "level " << level;
    EXPECT_NE(r.rollouts[0].positions, r.rollouts[2].positions) << "level " << level;
    for (const AlphaRollout& a : r.rollouts) EXPECT_FALSE(a.diverged()) << "level " << level;
  }
  PyramidModel future = future_goal_pyramid();
  const InterpolationResult r = interpolate_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                    future, config_of(2, *motions));
  EXPECT_EQ(r.rollouts[0].positions,
            controller_rollout(s.model, future, motions, 2, kClipA, 12, 3)[0]);
}

TEST(LatentInterpolation, AlphaOneTracksClipBReanchoredOntoTheStart) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  for (int level = 1; level <= 3; level += 2) {
    const InterpolationResult r = interpolate_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                      s.pyramid, config_of(level, *motions));
    EXPECT_EQ(r.rollouts[2].positions,
              anchored_rollout(s.model, s.pyramid, motions, level, kClipA, kClipB, 12, 3)[2])
        << "level " << level;
    EXPECT_NE(r.anchor_yaw, 0.0);
  }
}

TEST(LatentInterpolation, IsDeterministicFiniteAndRecordsEveryAlpha) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  InterpolationConfig config = config_of(2, *motions);
  config.alphas = {0.0, 0.25, 0.5, 0.75, 1.0};
  const std::string path = mpyr::testing::temp_path("latent_interpolation", "alphas.traj");
  const InterpolationResult a =
      interpolate_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config, path);
  const InterpolationResult b =
      interpolate_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config);
  ASSERT_EQ(a.rollouts.size(), 5u);
  for (size_t i = 0; i < a.rollouts.size(); ++i) {
    EXPECT_EQ(a.rollouts[i].positions, b.rollouts[i].positions);
    EXPECT_EQ(a.rollouts[i].distance_b, b.rollouts[i].distance_b);
    EXPECT_EQ(a.rollouts[i].positions.size(), 12u);
    for (const double f : feature_values(a.rollouts[i].features)) EXPECT_TRUE(std::isfinite(f));
    EXPECT_TRUE(std::isfinite(a.rollouts[i].distance_a));
    EXPECT_FALSE(a.rollouts[i].diverged());
    EXPECT_FALSE(a.rollouts[i].features.fell());
    EXPECT_GE(a.rollouts[i].features.foot_contact, 0.0);
    EXPECT_LE(a.rollouts[i].features.foot_contact, 1.0);
  }
  ASSERT_EQ(a.trends.size(), static_cast<size_t>(kFeatureCount + 2));
  EXPECT_EQ(a.trend_alphas, 5);
  EXPECT_EQ(a.trends.back().name, "distance_b_m");
  for (const AlphaTrend& t : a.trends) {
    EXPECT_GE(t.spearman, -1.0) << t.name;
    EXPECT_LE(t.spearman, 1.0) << t.name;
    EXPECT_GE(t.jump_share, 0.0) << t.name;
    EXPECT_LE(t.jump_share, 1.0) << t.name;
    if (t.largest_jump > 0.0) {
      EXPECT_LT(t.jump_from, t.jump_to) << t.name;
    }
    EXPECT_GE(t.jump_from, 0.0);
    EXPECT_LE(t.jump_to, 1.0);
  }
  EXPECT_NE(interpolation_json(a).find("\"trends\""), std::string::npos);
  const engine::Trajectory trajectory = engine::read_trajectory(path);
  EXPECT_EQ(trajectory.env_count, 5);
  std::filesystem::remove(path);
}

TEST(LatentInterpolation, SpearmanRanksWithTies) {
  const std::vector<double> x = {0.0, 0.25, 0.5, 0.75, 1.0};
  EXPECT_DOUBLE_EQ(spearman_correlation(x, {1, 2, 3, 10, 11}), 1.0);
  EXPECT_DOUBLE_EQ(spearman_correlation(x, {5, 4, 3, 2, -7}), -1.0);
  EXPECT_EQ(spearman_correlation(x, {2, 2, 2, 2, 2}), 0.0);  // constant: no trend
  const double tied = spearman_correlation(x, {1, 1, 2, 3, 3});
  EXPECT_GT(tied, 0.9);
  EXPECT_LT(tied, 1.0);
}

TEST(LatentInterpolation, RefusesBadClipsAlphasAndLevels) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  InterpolationConfig config = config_of(1, *motions);
  config.clips = motions->clip(kClipA).name + ",nope";
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("no clip 'nope'"), std::string::npos);
  config.clips = motions->clip(kClipA).name;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("two names"), std::string::npos);
  config = config_of(1, *motions);
  config.alphas = {0.0, 1.5};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("outside [0, 1]"), std::string::npos);
  config.alphas = {-0.25, 0.5};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("outside [0, 1]"), std::string::npos);
  config.alphas = {0.5, 0.25};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("increase"), std::string::npos);
  config.alphas = {};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("no alphas"), std::string::npos);
  config = config_of(4, *motions);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("level 4"), std::string::npos);
}

}  // namespace
}  // namespace mpyr::pyramid
