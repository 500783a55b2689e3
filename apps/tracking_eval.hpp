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
#include "rl/ppo_config.hpp"

namespace mpyr::apps {

struct ClipTracking {
  std::string name;
  bool success = false;
  int steps = 0;
  double g_mpjpe_mm = 0.0, g_rot_deg = 0.0, l_rot_deg = 0.0, j_norm = 0.0;
};

// PHC's evaluation protocol (the paper's Succ follows it): while evaluating, an episode fails when
// a body is more than 0.5 m from its reference (UHC's distance); training terminates at 0.25 m.
inline constexpr double kEvalTerminationDistance = 0.5;

struct TrackingEvaluation {
  double termination_distance = kEvalTerminationDistance;  // m
  std::vector<ClipTracking> clips;
  // means over the clips; success_rate in [0, 1]
  double success_rate = 0.0, g_mpjpe_mm = 0.0, g_rot_deg = 0.0, l_rot_deg = 0.0, j_norm = 0.0;
};

struct TrackingEvalRequest {
  std::string checkpoint;  // a run's checkpoint.ckpt or an exported policy.ckpt
  rl::PpoConfig config;    // the run's config (network shapes, seed)
  TeacherOptions options;  // motions, engine options (gain scale)
  double termination_distance = kEvalTerminationDistance;  // m; 0.25 for the training rule
  std::optional<std::string> record_path;
  int record_clips = 4;
};

TrackingEvaluation evaluate_tracking(const TrackingEvalRequest& request);

// {"overall": {"success_rate", "g_mpjpe_mm", "g_rot_deg", "l_rot_deg", "j_norm", "clips",
//  "termination_distance_m"}, "clips": [...]}
std::string tracking_json(const TrackingEvaluation& evaluation);
void print_tracking_table(std::FILE* out, const TrackingEvaluation& evaluation);

// The config next to a checkpoint (its run's or export's config.txt), or `override_path`.
rl::PpoConfig config_for_checkpoint(const std::string& checkpoint, const std::optional<std::string>& override_path);

}  // namespace mpyr::apps
