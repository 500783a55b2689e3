// The tracking evaluation behind `mpyr eval tracking` and `mpyr export teacher`: every clip is
// played once from its start by one env with the policy's mean action; per clip and overall: Succ
// (no termination before the clip ends), E_g-mpjpe (mm), E_g-rot and E_l-rot (deg), and J_norm,
// the mean absolute hinge acceleration (rad/s^2, from hinge velocities at 30 Hz; lower is
// smoother; docs/teacher.md).
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "apps/teacher_setup.hpp"
#include "humanoid/tracking.hpp"
#include "nn/checkpoint.hpp"
#include "rl/ppo_config.hpp"

namespace mpyr::apps {

struct ClipTracking {
  std::string name;
  bool success = false;
  int steps = 0;
  double g_mpjpe_mm = 0.0, g_rot_deg = 0.0, l_rot_deg = 0.0, j_norm = 0.0;
};

// When an evaluation rollout fails. PHC's evaluator (the paper's Succ follows PHC) ends a clip
// when the bodies are on average more than 0.5 m from the reference (UHC's condition); training
// ends episodes when any body is more than 0.25 m away, the strict rule.
enum class FailureRule { Phc, Strict };
humanoid::TrackingRewardConfig failure_config(FailureRule rule);
const char* describe(FailureRule rule);

struct TrackingEvaluation {
  FailureRule failure = FailureRule::Phc;
  std::vector<ClipTracking> clips;
  // means over the clips; success_rate in [0, 1]
  double success_rate = 0.0, g_mpjpe_mm = 0.0, g_rot_deg = 0.0, l_rot_deg = 0.0, j_norm = 0.0;
};

struct TrackingEvalRequest {
  std::string checkpoint;  // a run's checkpoint.ckpt or an exported policy.ckpt
  const nn::Checkpoint* policy = nullptr;  // or a policy in memory (then `checkpoint` only labels it)
  rl::PpoConfig config;    // the run's config (network shapes, seed)
  // GEMM precision of the policy; unset: the config's. A bf16 policy on a CPU without a native
  // bf16 matmul is evaluated in f32 (with a note on stderr): same weights, rounding differs.
  std::optional<nn::MatmulPrecision> precision;
  TeacherOptions options;  // motions, engine options (gain scale)
  FailureRule failure = FailureRule::Phc;
  std::optional<std::string> record_path;
  int record_clips = 4;
};

TrackingEvaluation evaluate_tracking(const TrackingEvalRequest& request);

// {"overall": {"success_rate", "g_mpjpe_mm", "g_rot_deg", "l_rot_deg", "j_norm", "clips",
//  "failure_rule"}, "clips": [...]}
std::string tracking_json(const TrackingEvaluation& evaluation);
// {"success_rate", "g_mpjpe_mm", "g_rot_deg", "l_rot_deg", "j_norm"}: the overall figures alone.
std::string tracking_overall_json(const TrackingEvaluation& evaluation);
void print_tracking_table(std::FILE* out, const TrackingEvaluation& evaluation);

// The config next to a checkpoint (its run's or export's config.txt), or `override_path`.
rl::PpoConfig config_for_checkpoint(const std::string& checkpoint, const std::optional<std::string>& override_path);

}  // namespace mpyr::apps
