// Synthetic walking clips: root path and hinge harmonics drawn from counter-based streams of
// (seed, clip), so a set is the same whatever order or size it is generated in.
#include "bench/humanoid/synthetic_motion_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "engine/random.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"
#include "humanoid/motion_quality.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::bench {
namespace {

using humanoid::kHingeCount;
using humanoid::Quat;

constexpr double kPi = std::numbers::pi;
constexpr double kFps = 30.0;
constexpr int kHarmonics = 3;
constexpr int kLegHinges = 12;  // L_Hip..L_Toe are hinges 0-11, R_Hip..R_Toe 12-23

// Mean and standard deviation (rad) of each hinge over the 1412 frames of the bundled
// data/motions/cmu.motionset, joints 1-23 in kSmplJointNames order, axes x, y, z.
constexpr double kMean[kHingeCount] = {
    -0.28, -0.11, -0.06, 0.40,  0.02,  0.11,  -0.32, 0.10,  -0.31, 0.06,  0.06,  0.00,
    -0.32, 0.08,  0.11,  0.43,  -0.02, -0.12, -0.18, -0.12, 0.35,  0.05,  -0.07, -0.01,
    -0.01, 0.00,  0.02,  -0.36, 0.00,  0.00,  0.38,  -0.01, 0.03,  -0.73, -0.04, -0.03,
    0.95,  -0.07, 0.04,  0.01,  -0.02, 0.05,  -0.11, -0.42, -1.45, 0.40,  -0.50, 0.65,
    -0.12, 0.00,  0.03,  0.08,  0.13,  0.40,  0.01,  0.01,  -0.06, 0.02,  0.39,  1.39,
    0.43,  0.58,  -0.70, 0.01,  -0.02, -0.03, 0.00,  -0.16, -0.24};
constexpr double kSpread[kHingeCount] = {
    0.36, 0.23, 0.15, 0.48, 0.03, 0.02, 0.25, 0.24, 0.17, 0.23, 0.08, 0.02, 0.33, 0.18,
    0.15, 0.44, 0.03, 0.03, 0.22, 0.17, 0.07, 0.23, 0.08, 0.03, 0.22, 0.05, 0.07, 0.07,
    0.07, 0.04, 0.17, 0.04, 0.08, 0.24, 0.14, 0.12, 0.14, 0.04, 0.08, 0.05, 0.10, 0.15,
    0.44, 0.32, 0.38, 0.61, 0.30, 0.80, 0.33, 0.01, 0.00, 0.67, 0.36, 0.68, 0.03, 0.08,
    0.08, 0.37, 0.29, 0.32, 0.61, 0.27, 0.79, 0.28, 0.01, 0.01, 0.00, 0.53, 0.21};

std::string model_path() {
  if (const char* path = std::getenv("MPYR_MODEL")) return path;
  return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "assets" /
          "smpl_humanoid.xml")
      .string();
}

double uniform(std::uint64_t seed, int clip, std::uint64_t stream, std::uint64_t index) {
  return engine::random_uniform(seed, static_cast<std::uint64_t>(clip), stream, index);
}

// Weights of sin(k theta) and cos(k theta), k = 1..3, of every hinge: a random split of the
// CMU spread over the harmonics with random phases; the right leg repeats the left half a
// stride later.
struct Harmonics {
  double sin_weight[kHingeCount][kHarmonics], cos_weight[kHingeCount][kHarmonics];
};

Harmonics draw_harmonics(std::uint64_t seed, int clip) {
  Harmonics w{};
  for (int h = 0; h < kHingeCount; ++h) {
    const bool right_leg = h >= kLegHinges && h < 2 * kLegHinges;
    const auto drawn = static_cast<std::uint64_t>(right_leg ? h - kLegHinges : h);
    double share[kHarmonics], norm = 0.0;
    for (int k = 0; k < kHarmonics; ++k) {
      share[k] = uniform(seed, clip, 1 + drawn, static_cast<std::uint64_t>(k));
      norm += share[k] * share[k];
    }
    for (int k = 0; k < kHarmonics; ++k) {
      // sum of a_k sin(k theta + phi_k) has standard deviation sqrt(sum a_k^2 / 2) = spread
      const double amplitude = kSpread[h] * std::sqrt(2.0 / norm) * share[k];
      double phase = 2 * kPi * uniform(seed, clip, 100 + drawn, static_cast<std::uint64_t>(k));
      if (right_leg) phase += (k + 1) * kPi;
      w.sin_weight[h][k] = amplitude * std::cos(phase);
      w.cos_weight[h][k] = amplitude * std::sin(phase);
    }
  }
  return w;
}

humanoid::MotionClip synthetic_clip(const engine::Model& model, const humanoid::HingeLayout& layout,
                                    int c, std::uint64_t seed) {
  humanoid::MotionClip clip;
  char name[32];
  std::snprintf(name, sizeof name, "synth_%05d", c);
  clip.name = name;
  clip.source = "<synthetic seed " + std::to_string(seed) + ">";
  clip.fps = kFps;
  clip.frame_count = 241 + static_cast<int>(uniform(seed, c, 0, 0) * 121);  // 8-12 s
  const double speed = 0.5 + uniform(seed, c, 0, 1);                        // m/s
  const double heading = 2 * kPi * uniform(seed, c, 0, 2);
  const double stride_hz = 0.7 + 0.4 * speed;
  // At heading 0 the Pelvis has the CMU clips' rest frame (a quarter turn about x: Y up to Z
  // up) and walks along -y as they do.
  const double forward[2] = {std::sin(heading), -std::cos(heading)};
  const Harmonics w = draw_harmonics(seed, c);
  const auto frames = static_cast<std::size_t>(clip.frame_count);
  clip.root_position.reserve(3 * frames);
  clip.root_rotation.reserve(4 * frames);
  clip.hinge_angle.reserve(kHingeCount * frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / kFps, theta = 2 * kPi * stride_hz * t;
    const double sway = 0.03 * std::sin(theta);
    clip.root_position.push_back(speed * t * forward[0] - sway * forward[1]);
    clip.root_position.push_back(speed * t * forward[1] + sway * forward[0]);
    clip.root_position.push_back(0.92 + 0.015 * std::cos(2 * theta));
    const Quat yaw = humanoid::quat_from_axis_rotation(2, heading + 0.05 * std::sin(theta));
    const Quat upright = humanoid::quat_from_axis_rotation(0, kPi / 2 + 0.03 * std::sin(2 * theta));
    const Quat q = humanoid::quat_normalized(humanoid::quat_multiply(yaw, upright));
    clip.root_rotation.insert(clip.root_rotation.end(), q.begin(), q.end());
    const double s[kHarmonics] = {std::sin(theta), std::sin(2 * theta), std::sin(3 * theta)};
    const double co[kHarmonics] = {std::cos(theta), std::cos(2 * theta), std::cos(3 * theta)};
    for (int h = 0; h < kHingeCount; ++h) {
      double angle = kMean[h];
      for (int k = 0; k < kHarmonics; ++k)
        angle += w.sin_weight[h][k] * s[k] + w.cos_weight[h][k] * co[k];
      // the model's range is of qpos = hinge angle + qpos0
      const double qpos0 = model.qpos0[static_cast<std::size_t>(layout.qpos[h])];
      clip.hinge_angle.push_back(
          std::clamp(angle + qpos0, layout.range_lower[h], layout.range_upper[h]) - qpos0);
    }
  }
  return clip;
}

// Shifts each frame's Pelvis so that the lowest point of the body's shapes is at z = 0.
void ground_frames(const engine::Model& model, const humanoid::HingeLayout& layout,
                   humanoid::MotionClip& clip) {
  humanoid::MotionSet one;
  one.clips.push_back(clip);
  const humanoid::MotionLibrary library(std::move(one), model);
  const humanoid::MotionLibrary::Frames& frames = library.frames(0);
  constexpr std::size_t kBodies = humanoid::kSmplJointCount;
  for (std::size_t f = 0; f < static_cast<std::size_t>(clip.frame_count); ++f)
    clip.root_position[3 * f + 2] -=
        humanoid::lowest_geom_height(model, layout, &frames.body_position[f * kBodies * 3],
                                     &frames.body_rotation[f * kBodies * 4]);
}

}  // namespace

const engine::Model& humanoid_model() {
  static const engine::Model model = engine::load_mjcf(model_path());
  return model;
}

humanoid::MotionSet synthetic_motion_set(const engine::Model& model, int clips, std::uint64_t seed,
                                         bool grounded) {
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  humanoid::MotionSet set;
  set.clips.reserve(static_cast<std::size_t>(std::max(clips, 0)));
  for (int c = 0; c < clips; ++c) {
    set.clips.push_back(synthetic_clip(model, layout, c, seed));
    if (grounded) ground_frames(model, layout, set.clips.back());
  }
  return set;
}

}  // namespace mpyr::bench
