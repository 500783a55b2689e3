// Edit locality (pyramid/latent_edit.hpp) over the seeded pyramid of the interface tests: an edit
// of size 0 leaves every env the unedited one to the bit (locality 0, a zero decay curve); a real
// edit moves the body (a positive peak, locality of at least one step) and the same call gives
// the same result; bad levels, clips, steps and sizes are refused with messages naming them.
#include "pyramid/latent_edit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "interface_scene.hpp"
#include "probe_rollouts.hpp"

namespace mpyr::pyramid {
namespace {

using namespace probe_testing;

EditConfig config_of(int level) {
  EditConfig config;
  config.level = level;
  config.clip = 1;
  config.edit_step = 10;
  config.window = 12;
  config.directions = 3;
  return config;
}

std::string refusal(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> m,
                    PyramidModel& pyramid, const EditConfig& config) {
  try {
    edit_locality(model, m, rl::HumanoidEnvConfig{}, pyramid, config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(EditLocality, AnEmptyEditChangesNothing) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  for (int level = 1; level <= 3; ++level) {
    EditConfig config = config_of(level);
    config.size = 0.0;
    const EditResult r = edit_locality(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config);
    EXPECT_EQ(r.diverged, 0) << "level " << level;
    ASSERT_EQ(r.locality.size(), 3u);
    for (const int l : r.locality) EXPECT_EQ(l, 0) << "level " << level;
    for (const uint8_t settled : r.settled) EXPECT_TRUE(settled);
    ASSERT_EQ(r.decay_m.size(), 12u);
    for (const double d : r.decay_m) EXPECT_EQ(d, 0.0) << "level " << level;
    EXPECT_EQ(r.mean_locality, 0.0);
  }
}

TEST(EditLocality, AnEditMovesTheBodyAndIsDeterministic) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  for (int level = 1; level <= 3; level += 2) {
    EditConfig config = config_of(level);
    config.size = 3.0;
    config.tolerance = 1e-7;  // the calmed decoders move the body by millimetres
    const EditResult a = edit_locality(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config);
    const EditResult b = edit_locality(s.model, motions, rl::HumanoidEnvConfig{}, s.pyramid, config);
    EXPECT_EQ(a.decay_m, b.decay_m);
    EXPECT_EQ(a.locality, b.locality);
    EXPECT_GT(a.peak_m, 0.0) << "level " << level;
    EXPECT_GT(a.decay_m[0], 0.0) << "level " << level;  // the edited decision acts at once
    EXPECT_GE(a.mean_locality, 1.0) << "level " << level;
    for (const int l : a.locality) {
      EXPECT_GE(l, 0);
      EXPECT_LE(l, config.window);
    }
    EXPECT_NE(edit_json(a).find("\"decay_m\""), std::string::npos);
  }
}

TEST(EditLocality, RefusesBadLevelsClipsStepsAndSizes) {
  Scene s;
  calm(s.pyramid);
  const auto motions = rl::testing_assets::bundled_motions(s.model);
  EditConfig config = config_of(4);
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("level 4"), std::string::npos);
  config = config_of(2);
  config.edit_step = 7;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("not a multiple of H_2 = 5"),
            std::string::npos);
  config = config_of(1);
  config.clip = 1000;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("clip 1000"), std::string::npos);
  config = config_of(1);
  config.size = -1.0;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("size"), std::string::npos);
  config = config_of(1);
  config.window = 0;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("window"), std::string::npos);
  // a window past the clip's end (its last frame held) is refused, one that ends on it is not
  const double dt = rl::HumanoidEnvConfig{}.control_dt();
  const int fits = static_cast<int>(std::floor(motions->duration(config.clip) / dt + 1e-6));
  config = config_of(1);
  config.window = fits - config.edit_step + 1;
  EXPECT_NE(refusal(s.model, motions, s.pyramid, config).find("shorter than the edit step"),
            std::string::npos);
  config.window = fits - config.edit_step;
  EXPECT_EQ(refusal(s.model, motions, s.pyramid, config), "accepted");
}

}  // namespace
}  // namespace mpyr::pyramid
