// Latent composition (paper, "Multi-Level Motion Editing and Reuse"; issue 15): a coarse context
// from one clip with edits at a finer level from another. Every env starts on clip A's reference
// state at time 0 and runs the pyramid from the context level C: at each level-C boundary z_C is
// the tracking encoder's mean for clip A (pyramid/clip_encoder.hpp); D_C .. D_{m+1} unfold it, and
// at each level-m boundary (m < C) the decoded z_m gets the edit
//   z_m = D_{m+1}(z_{m+1}, s^p, j) + w (q_m(B) - q_m(A)),
// the difference of the level-m encoder means of clip B (re-anchored onto A's start,
// humanoid/reference_anchor.hpp) and of clip A against the env's own state, carried by the
// runtime's residual path (PyramidRuntime::set_residual, as Residual Interfaces carry theirs).
// One env per weight w; w = 0 is A's level-C tracking controller to the bit. Beside them, the
// edit's source alone: clip B tracked at level m from the same start (its own rollout). Per
// weight: the motion features (pyramid/motion_features.hpp), the mean body distance to A's and to
// B's reference, and per feature the share of the way from A's context (w = 0) to B's source the
// composite moved: (f_w - f_0) / (f_B - f_0).
#pragma once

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

struct CompositionConfig {
  int context_level = 3;              // C: the coarse context, from clip A
  int edit_level = 1;                 // m (1 .. C - 1): the edits, from clip B
  std::string clips = "35_17,80_10";  // "A,B": two clip names of the motion library
  std::vector<double> weights = {0.0, 0.5, 1.0};  // w >= 0, increasing
  int steps = 30;                                 // control steps of the snippet
  uint64_t seed = 1;
};

struct ComposedRollout {
  double weight = 0.0;
  MotionFeatures features;                  // over the steps before any divergence
  double distance_a = 0.0, distance_b = 0.0;  // m: mean body distance to each reference
  // inherited[f]: (f_w - f_0) / (f_source - f_0) per feature (kFeatureNames order); NaN where
  // the source and the context differ by less than the feature's tolerance
  // (kFeatureTolerances) or either diverged
  std::vector<double> inherited;
  int diverged_at = 0;  // control step (1 ..) in which the physics diverged; 0: never
  bool diverged() const { return diverged_at > 0; }
  std::vector<std::vector<double>> positions;  // [steps][72] after each control step
};

struct CompositionResult {
  int context_level = 0, edit_level = 0, steps = 0;
  std::string clip_a, clip_b;
  double anchor_yaw = 0.0;  // rad: the turn that re-anchored clip B onto clip A's start
  std::vector<ComposedRollout> rollouts;  // one per weight
  ComposedRollout source;  // clip B tracked at the edit level alone (weight: 1, inherited: 1)
};

// Throws std::invalid_argument for levels the pyramid lacks or an edit level not below the
// context level, clips that are not two names of the library, no weights, a negative or
// decreasing weight, or steps < 1. recording: the composed rollouts (env i = weights[i]).
CompositionResult compose_latents(const engine::Model& model,
                                  std::shared_ptr<const humanoid::MotionLibrary> motions,
                                  rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                  const CompositionConfig& config,
                                  const std::optional<std::string>& recording = std::nullopt);

// {"context_level": .., "edit_level": .., "weights": [{"weight": .., "inherited": {..}}], ..}
std::string composition_json(const CompositionResult& result);

}  // namespace mpyr::pyramid
