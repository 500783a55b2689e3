// The tracking evaluation behind `mpyr eval tracking`, the teacher's and the pyramid's periodic
// evaluations and their exports: every clip is played once from its start by one env under any
// TrackingController; per clip and overall: Succ (no failure before the clip ends), E_g-mpjpe
// (mm), E_g-rot and E_l-rot (deg), and J_norm, the mean absolute hinge acceleration (rad/s^2,
// from hinge velocities at the control rate; lower is smoother; docs/teacher.md).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "humanoid/tracking.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/tracking_controller.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::rl {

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
const char* failure_rule_name(FailureRule rule);  // "phc" | "strict"

struct TrackingEvaluation {
  FailureRule failure = FailureRule::Phc;
  std::vector<ClipTracking> clips;
  // means over the clips; success_rate in [0, 1]
  double success_rate = 0.0, g_mpjpe_mm = 0.0, g_rot_deg = 0.0, l_rot_deg = 0.0, j_norm = 0.0;
};

// Sets the overall figures of `evaluation` to the means over its clips.
void summarize(TrackingEvaluation& evaluation);
// The evaluation of the clips with these indices (in this order), overall figures over them alone.
TrackingEvaluation select_clips(const TrackingEvaluation& evaluation, const std::vector<int>& clips);

// Optional trajectory of the first clips' rollouts, with their reference as a ghost.
struct TrackingRecording {
  std::string path;
  int clips = 4;
  std::string label;
};

class TrackingEvaluator {
 public:
  // env: the tracking env settings (physics, substeps; num_envs and the episode cap are the
  // evaluator's: one env per clip, as long as the longest clip). task: the control period and
  // seed; its reward, clip choice and frame keeping are the evaluator's.
  TrackingEvaluator(const engine::Model& model,
                    std::shared_ptr<const humanoid::MotionLibrary> motions, HumanoidEnvConfig env,
                    TrackingTaskConfig task = {});

  TrackingEvaluation evaluate(
      TrackingController& controller, FailureRule failure,
      const std::optional<TrackingRecording>& recording = std::nullopt) const;

  int clip_count() const { return motions_->clip_count(); }
  double control_dt() const { return task_.control_dt; }

 private:
  engine::Model model_;
  std::shared_ptr<const humanoid::MotionLibrary> motions_;
  HumanoidEnvConfig env_;
  TrackingTaskConfig task_;
};

}  // namespace mpyr::rl
