// Latent traversal (paper, "Motion Naturalness from Sampling and Traversal"; issue 15): from one
// proprioceptive state (a bundled clip's reference state), every coordinate k of a level's latent
// is moved alone from -range to +range standard deviations of the level's prior at that state,
// z = mu(s^p) + v sigma_k(s^p) e_k, and each cell is rolled out closed loop through the frozen
// decoders for `steps` control steps (H_l by default; the same offset is held at later
// boundaries). A coordinate's effect is the mean body-position change it causes: the mean over the
// cells with v != 0, the snippet's steps and the 24 bodies of |p_body - p_body(v = 0)| (m).
// Coordinates are ranked by effect; the participation ratio (sum e)^2 / sum e^2 (1 .. latent_dim)
// says how many of them matter.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::pyramid {

struct TraversalConfig {
  int level = 3;
  int clip = 0;        // the start state: clip `clip` of the motion library at time 0
  int values = 5;      // offsets per coordinate, evenly from -range to +range (odd: 0 included)
  double range = 2.0;  // in prior standard deviations
  int steps = 0;       // control steps per cell; 0: the level's horizon H_l
  uint64_t seed = 1;
};

struct TraversalResult {
  int level = 0, steps = 0, values = 0;
  double range = 0.0;
  std::vector<double> offsets;     // [values], in prior standard deviations
  std::vector<double> prior_mean;  // [latent_dim] at the start state
  std::vector<double> prior_std;
  std::vector<double> effect_m;  // [latent_dim] mean body-position change (m)
  std::vector<int> ranking;      // coordinates by decreasing effect
  double participation_ratio = 0.0;
  int falls = 0;  // cells whose root went below 0.15 m
  // Cells whose physics diverged (a flagged lane, which the env restarts at the clip's start):
  // left out of the effects, with every cell of a coordinate whose v = 0 cell diverged.
  int diverged = 0;
};

// Rolls out latent_dim x values envs at once (env k * values + j: coordinate k, offset j).
// recording: when set, a second rollout of the `top` highest-ranked coordinates' cells (env
// i * values + j: the i-th ranked coordinate) is written there as a trajectory.
TraversalResult traverse_latents(const engine::Model& model,
                                 std::shared_ptr<const humanoid::MotionLibrary> motions,
                                 rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                 const TraversalConfig& config,
                                 const std::optional<std::string>& recording = std::nullopt,
                                 int top = 3);

// {"level": .., "steps": .., "offsets": [..], "effect_m": [..], "ranking": [..], ...}
std::string traversal_json(const TraversalResult& result);

}  // namespace mpyr::pyramid
