// A quantitative multi-level editing benchmark (issue 15; the paper names one as future work):
// four numbers per level, each from closed-loop rollouts through the frozen pyramid on bundled
// clips with fixed seeds.
//  - Interpolation (pyramid/latent_interpolation.hpp): per clip pair and motion feature that the
//    pair separates (|f(alpha=1) - f(alpha=0)| above the feature's tolerance, kFeatureTolerances),
//    the Spearman correlation of the feature with alpha, signed so that +1 is a monotone move from
//    A's value to B's, and the share of the whole change in the largest neighbouring jump
//    (1 / (alphas - 1) for an even move, 1 for a switch); both averaged.
//  - Transition: for every ordered pair (A, B) of the transition clips, one env tracks A through
//    the level (encoder means) for `segment_steps`, then B, re-anchored onto the humanoid where it
//    switches. Upright: the Pelvis stays above 0.15 m and the physics never diverges. Matched: a
//    window of `match_window` steps after the switch whose mean motion features all lie within
//    tolerance of B's reference over the same steps (features_match); the match time is the
//    steps from the switch to the end of the first such window.
//  - Edit locality (pyramid/latent_edit.hpp): one-decision edits of 2 prior sigmas at step 10 of
//    the edit clips; mean steps until the motion is within 5 mm of the unedited one for good, and
//    the decay curve.
//  - Traversal (pyramid/latent_traversal.hpp): from the traversal clip's start, the effect of each
//    coordinate over +-2 prior sigmas for 10 steps (one z3 block); the top three, the median and the
//    participation ratio (how many coordinates matter).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/latent_edit.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::pyramid {

struct EditingBenchmarkConfig {
  std::vector<int> levels;  // empty: every level of the pyramid
  std::vector<std::pair<std::string, std::string>> interpolation_pairs = {
      {"35_17", "80_10"}, {"35_17", "16_07"}, {"07_01", "35_17"}, {"80_10", "16_07"}};
  std::vector<double> alphas = {0.0, 0.25, 0.5, 0.75, 1.0};
  int interpolation_steps = 30;
  std::vector<std::string> transition_clips;  // every ordered pair of these
  int segment_steps = 30;                     // a multiple of 10 (every level's horizon)
  int match_window = 10;
  // clips of at least edit_step + edit_window steps (2.33 s): walk, boxing, jump
  std::vector<std::string> edit_clips = {"07_01", "80_10", "16_07"};
  int edit_step = 10, edit_window = 60, edit_directions = 8;
  double edit_size = 2.0, edit_tolerance = 0.005;
  std::string traversal_clip = "80_10";
  int traversal_steps = 10;  // control steps per cell: one z3 block at every level
  uint64_t seed = 1;
};

struct LevelEditingScores {
  int level = 0, horizon = 0;
  // interpolation
  int interpolation_pairs = 0, separating_features = 0, interpolation_diverged = 0;
  double monotonicity = 0.0, jump_share = 0.0;
  // transition
  int transitions = 0, upright = 0, matched = 0;
  double median_match_s = 0.0;  // over the matched transitions (NaN for none)
  // edit locality
  int edits = 0, settled = 0, edit_diverged = 0;
  double mean_locality_steps = 0.0, edit_peak_m = 0.0;
  std::vector<double> decay_m;  // mean over the edit clips
  // traversal
  std::vector<double> top_effects_m;
  double median_effect_m = 0.0, participation_ratio = 0.0;
  int traversal_falls = 0, traversal_diverged = 0;
};

struct EditingBenchmark {
  double control_dt = 0.0;
  std::vector<LevelEditingScores> levels;
};

// progress(line): one line per finished stage, for the command's stderr (may be empty).
EditingBenchmark run_editing_benchmark(const engine::Model& model,
                                       std::shared_ptr<const humanoid::MotionLibrary> motions,
                                       const rl::HumanoidEnvConfig& env, PyramidModel& pyramid,
                                       const EditingBenchmarkConfig& config,
                                       const std::function<void(const std::string&)>& progress);

std::string editing_benchmark_json(const EditingBenchmark& benchmark,
                                   const EditingBenchmarkConfig& config);

}  // namespace mpyr::pyramid
