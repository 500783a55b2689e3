// The asset, the gains and the retargeted data fit together: with the root held on its reference
// (test-only assist: root qpos/qvel overwritten from the reference before every step), PD tracking
// of every clip of the bundled set (targets = reference hinge angles) in the engine keeps the mean
// hinge-angle error below 5 degrees and the mean body-position error below 5 cm.
// The gains are the tracking gains, kTrackingGainScale times the MJCF's (humanoid/tracking_gains.hpp);
// MPYR_PD_GAIN_SCALE overrides the scale for measurements. Measured (Simulator<float>, 120 Hz):
// with the MJCF's gains (scale 1) hinge errors are 0.5-2.1 deg but body-position errors 1.3-7.8 cm,
// so 07_01, 10_06, 16_27, 35_17 and 80_10 miss 5 cm; scale 2 fails only 35_17 (6.3 cm); scale 4
// passes every clip (<= 1.1 deg, <= 3.5 cm).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "engine/step.hpp"
#include "humanoid/body_state.hpp"
#include "humanoid/motion_set_file.hpp"
#include "humanoid/root_assist.hpp"
#include "humanoid/tracking_gains.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

TEST(PdTracking, EveryBundledClipWithTheRootAssist) {
  const engine::Model& model = testing::humanoid_model();
  const HingeLayout layout = HingeLayout::build(model);
  const MotionLibrary library(load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), model);
  engine::StepConfig config;
  config.gain_scale = kTrackingGainScale;
  if (const char* g = std::getenv("MPYR_PD_GAIN_SCALE")) config.gain_scale = std::atof(g);
  engine::Simulator<float> sim(model, config);
  const int n = library.clip_count();
  auto state = sim.make_state(n);
  std::vector<int> clips(static_cast<std::size_t>(n)), envs(static_cast<std::size_t>(n));
  double longest = 0;
  for (int c = 0; c < n; ++c) {
    clips[static_cast<std::size_t>(c)] = envs[static_cast<std::size_t>(c)] = c;
    longest = std::max(longest, library.duration(c));
  }
  const double dt = config.timestep;
  MotionFrameBatch ref, now;
  std::vector<double> times(static_cast<std::size_t>(n), 0.0);
  library.sample(clips, times, ref);
  set_reference_state(model, layout, ref, envs, state);
  std::vector<double> angle_error(static_cast<std::size_t>(n)), position_error(static_cast<std::size_t>(n));
  std::vector<long> samples(static_cast<std::size_t>(n));
  const long steps = static_cast<long>(longest / dt);
  for (long s = 0; s < steps; ++s) {
    // Assist: the root on the reference of this instant; targets: the hinge angles one step ahead.
    for (int e = 0; e < n; ++e) times[static_cast<std::size_t>(e)] = s * dt;
    library.sample(clips, times, ref);
    hold_root_on_reference(layout, ref, state);
    for (int e = 0; e < n; ++e) times[static_cast<std::size_t>(e)] = (s + 1) * dt;
    library.sample(clips, times, ref);
    set_pd_targets_from_reference(layout, ref, state);
    sim.step(state);
    body_state_from_engine(model, layout, state, now);
    for (int e = 0; e < n; ++e) {
      if ((s + 1) * dt > library.duration(e)) continue;
      const auto ue = static_cast<std::size_t>(e);
      double a = 0, p = 0;
      for (int h = 0; h < kHingeCount; ++h) a += std::abs(now.at(now.hinge_angle, h, e) - ref.at(ref.hinge_angle, h, e));
      for (int b = 0; b < kSmplJointCount; ++b)
        p += std::hypot(now.at(now.body_position, 3 * b, e) - ref.at(ref.body_position, 3 * b, e),
                        now.at(now.body_position, 3 * b + 1, e) - ref.at(ref.body_position, 3 * b + 1, e),
                        now.at(now.body_position, 3 * b + 2, e) - ref.at(ref.body_position, 3 * b + 2, e));
      angle_error[ue] += a / kHingeCount;
      position_error[ue] += p / kSmplJointCount;
      ++samples[ue];
    }
  }
  for (int e = 0; e < n; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const double mean_angle_deg = angle_error[ue] / static_cast<double>(samples[ue]) * 180 / std::numbers::pi;
    const double mean_position = position_error[ue] / static_cast<double>(samples[ue]);
    std::printf("gain_scale %g clip %-7s mean hinge error %6.2f deg, mean body position error %6.2f cm, flagged %d\n", config.gain_scale,
                library.clip(e).name.c_str(), mean_angle_deg, 100 * mean_position, state.flagged[ue]);
    EXPECT_EQ(state.flagged[ue], 0) << library.clip(e).name;
    EXPECT_LT(mean_angle_deg, 5.0) << library.clip(e).name;
    EXPECT_LT(mean_position, 0.05) << library.clip(e).name;
  }
}

}  // namespace
}  // namespace mpyr::humanoid
