// Latent interpolation (paper, "Multi-Level Motion Editing and Reuse"; issue 15): the level-M
// latents of two reference clips, mixed and decoded closed loop. Every env starts on clip A's
// reference state at time 0; at every level-M boundary, z_A and z_B are the tracking encoder's
// means (pyramid/clip_encoder.hpp) for clip A's reference and for clip B's, both against the
// env's own simulated state, and the env decodes z = (1 - alpha) z_A + alpha z_B. Clip B is
// re-anchored (humanoid/reference_anchor.hpp) onto the start state: its time-0 Pelvis put where
// clip A's starts, facing the same way. One env per alpha, one batch. Per alpha: simple motion
// features over the snippet (pyramid/motion_features.hpp) and the mean body distance to each
// clip's reference; per feature, the Spearman rank correlation between alpha and the feature and
// the largest change between neighbouring alphas.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/motion_features.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::pyramid {

struct InterpolationConfig {
  int level = 1;
  std::string clips = "35_17,80_10";  // "A,B": two clip names of the motion library
  std::vector<double> alphas = {0.0, 0.25, 0.5, 0.75, 1.0};  // increasing, in [0, 1]
  int steps = 30;                                            // control steps of the snippet
  uint64_t seed = 1;
};

struct AlphaRollout {
  double alpha = 0.0;
  // Over the steps before any divergence (features.steps of them):
  MotionFeatures features;
  // m: the mean over the steps and bodies of the distance to A's and to B's reference
  double distance_a = 0.0, distance_b = 0.0;
  // The control step (1 ..) in which the physics diverged (the engine flagged the lane and the
  // env restarted: pyramid/probe_rollout.hpp); 0: never.
  int diverged_at = 0;
  bool diverged() const { return diverged_at > 0; }
  // Body positions after each control step, [steps][72] (humanoid::MotionFrameBatch order).
  std::vector<std::vector<double>> positions;
};

// How one quantity changes with alpha, over the alphas whose rollouts did not diverge.
struct AlphaTrend {
  std::string name;
  double spearman = 0.0;                  // rank correlation with alpha (-1 .. 1; 0 for a constant)
  double largest_jump = 0.0;              // largest |f(next alpha) - f(alpha)|
  double jump_from = 0.0, jump_to = 0.0;  // the alphas of that pair
  double jump_share = 0.0;  // largest jump / sum of all neighbouring |changes| (0 for none)
};

struct InterpolationResult {
  int level = 0, horizon = 0, steps = 0;
  std::string clip_a, clip_b;
  double anchor_yaw = 0.0;  // rad: the turn that re-anchored clip B onto clip A's start
  std::vector<AlphaRollout> rollouts;
  // the features (kFeatureNames order), then "distance_a_m" and "distance_b_m"
  std::vector<AlphaTrend> trends;
  int trend_alphas = 0;  // how many alphas the trends are over (those that did not diverge)
};

// Spearman's rank correlation of (x, y) (average ranks for ties; 0 where either is constant).
double spearman_correlation(const std::vector<double>& x, const std::vector<double>& y);

// Throws std::invalid_argument for a level the pyramid lacks, clips that are not two names of
// the library, no alphas, an alpha outside [0, 1] or out of order, or steps < 1. recording: a
// trajectory of the rollout, env i = alphas[i].
InterpolationResult interpolate_latents(const engine::Model& model,
                                        std::shared_ptr<const humanoid::MotionLibrary> motions,
                                        rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                        const InterpolationConfig& config,
                                        const std::optional<std::string>& recording = std::nullopt);

// {"level": .., "clip_a": .., "alphas": [{"alpha": .., "root_speed_mps": .., ..}], "trends": [..]}
std::string interpolation_json(const InterpolationResult& result);

}  // namespace mpyr::pyramid
