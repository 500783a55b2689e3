// Latent composition (pyramid/latent_composition.hpp) over the seeded pyramid of the interface
// tests: weight 0 is the tracking latent controller of clip A at the context level to the bit
// (the edit path adds zeros), the source is clip B tracked at the edit level re-anchored onto A's
// start (each against a batch of as many envs: tests/pyramid/probe_rollouts.hpp); non-zero weights
// change the motion, the same call gives the same result, weight 0 inherits nothing; bad levels,
// clips and weights are refused with messages naming them.
#include "pyramid/latent_composition.hpp"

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

constexpr int kClipA = 1, kClipB = 4, kSteps = 12;

CompositionConfig config_of(int context, int edit, const humanoid::MotionLibrary& motions) {
  CompositionConfig config;
  config.context_level = context;
  config.edit_level = edit;
  config.clips = motions.clip(kClipA).name + "," + motions.clip(kClipB).name;
  config.weights = {0.0, 0.5, 1.0};
  config.steps = kSteps;
  return config;
}

std::string refusal(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> m,
                    PyramidModel& pyramid, const CompositionConfig& config) {
  try {
    compose_latents(model, m, rl::HumanoidEnvConfig{}, pyramid, config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(LatentComposition, WeightZeroIsTheContextLevelsTrackingControllerOfClipA) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  for (const auto& [context, edit] : {std::pair{3, 1}, std::pair{3, 2}, std::pair{2, 1}}) {
    const CompositionResult r = compose_latents(s.model, motions, rl::HumanoidEnvConfig{},
                                                s.pyramid, config_of(context, edit, *motions));
    ASSERT_EQ(r.rollouts.size(), 3u);
    EXPECT_EQ(r.rollouts[0].positions,
              controller_rollout(s.model, s.pyramid, motions, context, kClipA, kSteps, 3)[0])
        << "context " << context << " edit " << edit;
    EXPECT_NE(r.rollouts[0].positions, r.rollouts[1].positions) << context << "/" << edit;
    EXPECT_NE(r.rollouts[1].positions, r.rollouts[2].positions) << context << "/" << edit;
    EXPECT_EQ(r.source.positions,
              anchored_rollout(s.model, s.pyramid, motions, edit, kClipA, kClipB, kSteps, 1)[0])
        << "edit " << edit;
    for (const double v : r.rollouts[0].inherited) {
      if (std::isfinite(v)) {
        EXPECT_EQ(v, 0.0);
      }
    }
  }
}

TEST(LatentComposition, IsDeterministicFiniteAndRecordsEveryWeight) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  const CompositionConfig config = config_of(3, 2, *motions);
  const std::string path = mpyr::testing::temp_path("latent_composition", "weights.traj");
  const CompositionResult a =
      compose_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config, path);
  const CompositionResult b =
      compose_latents(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config);
  for (size_t i = 0; i < a.rollouts.size(); ++i) {
    EXPECT_EQ(a.rollouts[i].positions, b.rollouts[i].positions);
    EXPECT_EQ(a.rollouts[i].positions.size(), static_cast<size_t>(kSteps));
    EXPECT_FALSE(a.rollouts[i].diverged());
    EXPECT_TRUE(std::isfinite(a.rollouts[i].distance_a));
    EXPECT_TRUE(std::isfinite(a.rollouts[i].distance_b));
    EXPECT_EQ(a.rollouts[i].inherited.size(), static_cast<size_t>(kFeatureCount));
  }
  EXPECT_NE(a.anchor_yaw, 0.0);
  const std::string json = composition_json(a);
  EXPECT_NE(json.find("\"inherited\""), std::string::npos);
  EXPECT_NE(json.find("\"source\""), std::string::npos);
  EXPECT_EQ(engine::read_trajectory(path).env_count, 3);
  std::filesystem::remove(path);
}

TEST(LatentComposition, RefusesBadLevelsClipsAndWeights) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  CompositionConfig config = config_of(3, 3, *motions);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("edit level 3 must be below"),
            std::string::npos);
  config = config_of(1, 1, *motions);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("context level 1"),
            std::string::npos);
  config = config_of(4, 1, *motions);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("context level 4"),
            std::string::npos);
  config = config_of(3, 1, *motions);
  config.clips = "nope," + motions->clip(kClipB).name;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("no clip 'nope'"), std::string::npos);
  config = config_of(3, 1, *motions);
  config.weights = {0.5, 0.25};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("increase"), std::string::npos);
  config.weights = {-1.0};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find(">= 0"), std::string::npos);
  config.weights = {};
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("no weights"), std::string::npos);
}

}  // namespace
}  // namespace mpyr::pyramid
