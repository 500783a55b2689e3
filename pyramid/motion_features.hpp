// Simple motion features of a simulated humanoid over a snippet, for the representation probes
// (pyramid/latent_interpolation.hpp, latent_transition.hpp): per control step the horizontal
// Pelvis speed, the Pelvis height, each hand's height and which feet touch the floor, averaged
// over the snippet's steps; and the mean body distance of two body-frame batches.
#pragma once

#include <array>
#include <limits>

#include "humanoid/motion_library.hpp"

namespace mpyr::pyramid {

// A foot touches the floor when its ankle origin is below 0.10 m or its toe origin below 0.05 m
// (0.072 m and 0.016 m when the humanoid stands on flat feet).
inline constexpr double kAnkleContactHeight = 0.10, kToeContactHeight = 0.05;
// A probe's rollout has fallen once its Pelvis is below this height (about 0.94 m standing).
inline constexpr double kFallenRootHeight = 0.5;

struct MotionFeatures {
  int steps = 0;
  double root_speed = 0.0;                                 // m/s, horizontal, mean over the steps
  double root_height = 0.0;                                // m
  double left_hand_height = 0.0, right_hand_height = 0.0;  // m
  double foot_contact = 0.0;  // share of (step, foot) pairs in contact, 0 .. 1
  double min_root_height = std::numeric_limits<double>::infinity();  // m, the lowest step
  bool fell() const { return min_root_height < kFallenRootHeight; }
};

// The averaged features, in this order, and their names (JSON keys).
inline constexpr int kFeatureCount = 5;
inline constexpr std::array<const char*, kFeatureCount> kFeatureNames = {
    "root_speed_mps", "root_height_m", "left_hand_height_m", "right_hand_height_m",
    "foot_contact_rate"};
std::array<double, kFeatureCount> feature_values(const MotionFeatures& features);
// Two snippets' features match where every feature differs by at most its tolerance (m/s, m, m,
// m, share): the editing benchmark's transition match, and the composition probe's threshold for
// a source that differs from its context at all.
inline constexpr std::array<double, kFeatureCount> kFeatureTolerances = {0.25, 0.05, 0.10, 0.10,
                                                                         0.25};
bool features_match(const std::array<double, kFeatureCount>& a,
                    const std::array<double, kFeatureCount>& b);

// Sums over a snippet's steps; mean() divides them.
class MotionFeatureSums {
 public:
  // One control step of env `env` of `bodies` (simulated, humanoid::body_state_from_engine).
  void add(const humanoid::MotionFrameBatch& bodies, int env);
  MotionFeatures mean() const;

 private:
  MotionFeatures sums_;
};

// Mean over the 24 bodies of |p(a, env_a) - p(b, env_b)| (m).
double mean_body_distance(const humanoid::MotionFrameBatch& a, int env_a,
                          const humanoid::MotionFrameBatch& b, int env_b);

}  // namespace mpyr::pyramid
