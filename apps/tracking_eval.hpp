// `mpyr eval tracking` and `mpyr export teacher` over rl::TrackingEvaluator: a policy file (or a
// policy in memory) evaluated with its mean action, and the table and JSON the commands print.
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apps/teacher_setup.hpp"
#include "humanoid/tracking.hpp"
#include "nn/checkpoint.hpp"
#include "rl/ppo_config.hpp"
#include "rl/tracking_evaluator.hpp"

namespace mpyr::apps {

using rl::ClipTracking;
using rl::describe;
using rl::failure_config;
using rl::FailureRule;
using rl::TrackingEvaluation;

struct TrackingEvalRequest {
  std::string checkpoint;  // a run's checkpoint.ckpt or an exported policy.ckpt
  const nn::Checkpoint* policy = nullptr;  // or a policy in memory (then `checkpoint` only labels it)
  rl::PpoConfig config;    // the run's config (network shapes, seed)
  // GEMM precision of the policy; unset: the config's. A bf16 policy on a CPU without a native
  // bf16 matmul is evaluated in f32 (with a note on stderr): same weights, rounding differs.
  std::optional<nn::MatmulPrecision> precision;
  TeacherOptions options;  // motions, engine options (gain scale)
  std::shared_ptr<const humanoid::MotionLibrary> motions;  // options.motions already loaded (else loaded)
  FailureRule failure = FailureRule::Phc;
  std::optional<std::string> record_path;
  int record_clips = 4;
};

TrackingEvaluation evaluate_tracking(const TrackingEvalRequest& request);

// The evaluator of the motions and engine options (built once; it keeps model and motions). Give
// `motions` when the command has options.motions loaded already: a large set is not built twice.
rl::TrackingEvaluator make_tracking_evaluator(const TeacherOptions& options, uint64_t seed,
                                              std::shared_ptr<const humanoid::MotionLibrary> motions = nullptr);
// A policy file's mean action evaluated at a GEMM precision (bf16 falls back to f32, with a note,
// on a CPU without a native bf16 matmul).
TrackingEvaluation evaluate_policy(const rl::TrackingEvaluator& evaluator, const nn::Checkpoint& policy,
                                   nn::MatmulPrecision precision, FailureRule failure,
                                   const std::optional<rl::TrackingRecording>& recording = std::nullopt);

// Named rows over parts of an evaluation's clips (overall figures of each part).
using TrackingRows = std::vector<std::pair<std::string, TrackingEvaluation>>;
// The "training" and "held_out" rows of an evaluation of every clip of a set with this held-out
// split; none without one.
TrackingRows split_rows(const TrackingEvaluation& evaluation, const std::vector<int>& held_out);
// The clips `selection` names: "all", "training" or "held-out" (the split's parts), or a comma-
// separated list of clip names. Throws cli::UsageError naming the option and the clips.
std::vector<int> select_clip_indices(const std::string& selection, const humanoid::MotionLibrary& library,
                                     const std::vector<int>& held_out);

// A training run's eval.jsonl members for one failure rule: `"<name>": {overall figures}` of the
// training clips (every clip without a split) and, with a split, `"<name>_held_out": {...}` of the
// held-out ones, appended to `members` (", " first when it is not empty). Returns the training row,
// which the run's score and focusing look at.
TrackingEvaluation append_eval_rows(const TrackingEvaluation& all, const std::vector<int>& held_out,
                                    const std::string& name, std::string& members);

// What a fresh machine must still reach for a committed model to count as tracking, as the JSON
// object of its manifest's "regression": per row (overall, then each of `rows`) one clip more may
// fail and the position error may grow by a quarter (float rounding differs between CPUs, and
// small engine changes shift rollouts): {"min_success_rate", "max_g_mpjpe_mm", <row>: {...}}.
std::string regression_json(const TrackingEvaluation& evaluation, const TrackingRows& rows);
// The manifest's "split": {"file", "held_out": [names]}, or null without one.
std::string split_json(const std::string& file, const std::vector<int>& held_out, const humanoid::MotionLibrary& library);

// {"overall": {"success_rate", "g_mpjpe_mm", "g_rot_deg", "l_rot_deg", "j_norm", "clips",
//  "failure_rule"}, <row name>: {overall figures} for each row, "clips": [...]}
std::string tracking_json(const TrackingEvaluation& evaluation, const TrackingRows& rows = {});
// {"success_rate", "g_mpjpe_mm", "g_rot_deg", "l_rot_deg", "j_norm"}: the overall figures alone.
std::string tracking_overall_json(const TrackingEvaluation& evaluation);
void print_tracking_table(std::FILE* out, const TrackingEvaluation& evaluation, const TrackingRows& rows = {});

// The config next to a checkpoint (its run's or export's config.txt), or `override_path`.
rl::PpoConfig config_for_checkpoint(const std::string& checkpoint, const std::optional<std::string>& override_path);

}  // namespace mpyr::apps
