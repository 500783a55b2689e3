// Latent transition (pyramid/latent_transition.hpp) over the seeded pyramid of the interface
// tests: one segment is the interpolation probe at alpha 0 for its clip, to the bit; with two
// segments the rollout follows the first clip's exactly up to the asked boundary and departs
// right there; the same call gives the same result; bad segment lengths and clips are refused.
#include "pyramid/latent_transition.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "../support/temp_files.hpp"
#include "engine/trajectory.hpp"
#include "interface_scene.hpp"
#include "probe_rollouts.hpp"
#include "pyramid/latent_interpolation.hpp"

namespace mpyr::pyramid {
namespace {

constexpr int kClipA = 1, kClipB = 4;

TransitionConfig config_of(int level, const std::string& clips, int segment_steps) {
  TransitionConfig config;
  config.level = level;
  config.clips = clips;
  config.segment_steps = segment_steps;
  return config;
}

std::string refusal(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> m,
                    PyramidModel& pyramid, const TransitionConfig& config) {
  try {
    transition_latents(model, m, rl::HumanoidEnvConfig{}, pyramid, config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(LatentTransition, OneSegmentIsTheInterpolationAtAlphaZero) {
  Scene s;
  probe_testing::calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const std::string a = motions->clip(kClipA).name, b = motions->clip(kClipB).name;
  for (int level = 1; level <= 3; ++level) {
    const TransitionResult t = transition_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                  s.pyramid, config_of(level, a, 20));
    InterpolationConfig interpolation;
    interpolation.level = level;
    interpolation.clips = a + "," + b;
    interpolation.alphas = {0.0};
    interpolation.steps = 20;
    const InterpolationResult i =
        interpolate_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, interpolation);
    EXPECT_EQ(t.positions, i.rollouts[0].positions) << "level " << level;
    ASSERT_EQ(t.segments.size(), 1u);
    EXPECT_EQ(t.segments[0].anchor_yaw, 0.0);
    EXPECT_DOUBLE_EQ(t.segments[0].features.root_speed, i.rollouts[0].features.root_speed);
    EXPECT_TRUE(t.stable) << "level " << level;
  }
}

TEST(LatentTransition, SegmentsSwitchWhereAsked) {
  Scene s;
  probe_testing::calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const std::string a = motions->clip(kClipA).name, b = motions->clip(kClipB).name;
  const TransitionResult two =
      transition_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid,
                         config_of(2, a + "," + b + "," + a, 10));
  const TransitionResult one =
      transition_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config_of(2, a, 30));
  ASSERT_EQ(two.segments.size(), 3u);
  EXPECT_EQ(two.horizon, 5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(two.segments[static_cast<size_t>(k)].first_step, 10 * k);
    EXPECT_EQ(two.segments[static_cast<size_t>(k)].end_step, 10 * (k + 1));
    EXPECT_EQ(two.segments[static_cast<size_t>(k)].features.steps, 10);
  }
  EXPECT_EQ(two.segments[1].clip, b);
  EXPECT_NE(two.segments[1].anchor_yaw, 0.0);
  ASSERT_EQ(two.positions.size(), 30u);
  for (int t = 0; t < 10; ++t)
    EXPECT_EQ(two.positions[static_cast<size_t>(t)], one.positions[static_cast<size_t>(t)]) << t;
  EXPECT_NE(two.positions[10], one.positions[10]);  // clip B decides from step 10 on
}

TEST(LatentTransition, IsDeterministicAndRecordsTheReference) {
  Scene s;
  probe_testing::calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const std::string clips = motions->clip(kClipA).name + "," + motions->clip(kClipB).name;
  const std::string path = mpyr::testing::temp_path("latent_transition", "segments.traj");
  const TransitionResult a = transition_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                s.pyramid, config_of(3, clips, 20), path);
  const TransitionResult b = transition_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                s.pyramid, config_of(3, clips, 20));
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.segments[1].distance, b.segments[1].distance);
  EXPECT_NE(transition_json(a).find("\"segments\""), std::string::npos);
  const engine::Trajectory trajectory = engine::read_trajectory(path);
  EXPECT_EQ(trajectory.env_count, 1);
  EXPECT_EQ(trajectory.references.size(), 1u);
  std::filesystem::remove(path);
}

TEST(LatentTransition, RefusesBadSegmentsAndClips) {
  Scene s;
  probe_testing::calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const std::string a = motions->clip(kClipA).name;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config_of(2, a, 7)).find("multiple of H_2 = 5"),
            std::string::npos);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config_of(3, a, 10)).find("at least 20"),
            std::string::npos);
  EXPECT_NE(
      refusal(s.model, motions, s.pyramid, config_of(1, a + ",nope", 10)).find("no clip 'nope'"),
      std::string::npos);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config_of(5, a, 10)).find("level 5"),
            std::string::npos);
}

}  // namespace
}  // namespace mpyr::pyramid
