// Tracking evaluation: deterministic rollouts of every clip and the paper's tracking metrics.
#include "rl/tracking_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/trajectory.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/tracking_metrics.hpp"
#include "humanoid/trajectory_poses.hpp"

namespace mpyr::rl {
namespace {

// Sums over a clip's steps until divided by finish_clip.
struct ClipSums {
  double g_mpjpe = 0.0, g_rot = 0.0, l_rot = 0.0, j_norm = 0.0;
  int j_samples = 0;
};

void finish_clip(const ClipSums& sums, ClipTracking& clip) {
  const double to_deg = 180.0 / std::numbers::pi;
  clip.g_mpjpe_mm = 1000.0 * sums.g_mpjpe / clip.steps;
  clip.g_rot_deg = to_deg * sums.g_rot / clip.steps;
  clip.l_rot_deg = to_deg * sums.l_rot / clip.steps;
  clip.j_norm = sums.j_samples ? sums.j_norm / sums.j_samples : 0.0;
}

}  // namespace

humanoid::TrackingRewardConfig failure_config(FailureRule rule) {
  humanoid::TrackingRewardConfig config;  // training: any body > 0.25 m
  if (rule == FailureRule::Phc) {
    config.termination_distance = 0.5;
    config.termination_by_mean = true;
  }
  return config;
}

const char* describe(FailureRule rule) {
  return rule == FailureRule::Phc ? "mean body distance > 0.5 m (PHC's evaluation)"
                                  : "any body > 0.25 m (the training rule)";
}

const char* failure_rule_name(FailureRule rule) {
  return rule == FailureRule::Phc ? "phc" : "strict";
}

TrackingEvaluator::TrackingEvaluator(const engine::Model& model,
                                     std::shared_ptr<const humanoid::MotionLibrary> motions,
                                     HumanoidEnvConfig env, TrackingTaskConfig task)
    : model_(model), motions_(std::move(motions)), env_(std::move(env)), task_(std::move(task)) {
  const int clips = motions_->clip_count();
  double longest = 0.0;
  for (int c = 0; c < clips; ++c) longest = std::max(longest, motions_->duration(c));
  env_.num_envs = clips;
  env_.max_episode_steps = static_cast<int>(longest / task_.control_dt) + 2;
  task_.keep_scored_frames = true;
  task_.fixed_clips.clear();
  for (int c = 0; c < clips; ++c) task_.fixed_clips.push_back(c);
}

TrackingEvaluation TrackingEvaluator::evaluate(
    TrackingController& controller, FailureRule failure,
    const std::optional<TrackingRecording>& recording) const {
  const int clips = motions_->clip_count();
  TrackingTaskConfig task_config = task_;
  task_config.reward = failure_config(failure);
  auto task = std::make_shared<TrackingTask>(model_, motions_, task_config);
  HumanoidEnv env(model_, env_, task);
  controller.attach_task(*task, env.state());

  TrackingEvaluation result;
  result.failure = failure;
  result.clips.resize(static_cast<size_t>(clips));
  std::vector<ClipSums> sums(static_cast<size_t>(clips));
  for (int c = 0; c < clips; ++c) result.clips[c].name = motions_->clip(c).name;
  std::vector<uint8_t> finished(clips, 0), started(clips, 1);
  std::vector<double> previous_velocity(static_cast<size_t>(clips) * humanoid::kHingeCount, 0.0);
  std::vector<float> actions(static_cast<size_t>(clips) * env.action_dim());
  const int recorded = recording ? std::min(recording->clips, clips) : 0;
  engine::TrajectoryRecorder recorder(model_, std::max(recorded, 1), task_.control_dt);
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model_);
  std::vector<float> ghost(static_cast<size_t>(std::max(recorded, 1)) * model_.nbody() * 7);
  if (recording) {
    std::vector<std::string> labels;
    for (int e = 0; e < recorded; ++e) labels.push_back(result.clips[e].name);
    recorder.set_env_labels(labels);
    recorder.set_label(recording->label);
  }
  const double control_rate = 1.0 / task_.control_dt;
  VecEnvStep step = env.reset(task_.seed);
  int remaining = clips;
  while (remaining > 0) {
    controller.begin_episodes(started.data(), clips);
    std::fill(started.begin(), started.end(), 0);
    controller.act(step.observations.data(), clips, actions.data());
    step = env.step(actions.data());
    const auto& humanoid = task->last_humanoid();
    const auto& reference = task->last_reference();
    if (recording) {
      recorder.capture(env.state());
      humanoid::trajectory_poses(model_, layout, reference, recorded, ghost);
      recorder.capture_reference("reference", ghost);
      recorder.capture_channel("reward", std::span<const float>(step.rewards.data(), recorded));
    }
    for (int e = 0; e < clips; ++e) {
      if (finished[e]) continue;
      ClipTracking& clip = result.clips[e];
      ClipSums& s = sums[e];
      const humanoid::TrackingErrors errors = humanoid::tracking_errors(humanoid, reference, e);
      s.g_mpjpe += errors.global_position;
      s.g_rot += errors.global_rotation;
      s.l_rot += errors.local_rotation;
      for (int h = 0; h < humanoid::kHingeCount; ++h) {
        const double v = humanoid.at(humanoid.hinge_velocity, h, e);
        double& previous = previous_velocity[static_cast<size_t>(e) * humanoid::kHingeCount + h];
        if (clip.steps > 0) s.j_norm += std::fabs(v - previous) * control_rate;
        previous = v;
      }
      if (clip.steps > 0) s.j_samples += humanoid::kHingeCount;
      clip.steps += 1;
      if (step.terminated[e] || step.truncated[e]) {
        clip.success = !step.terminated[e];
        finished[e] = 1;
        --remaining;
      }
      // a finished clip's env restarts; its controller state restarts with it
      if (step.terminated[e] || step.truncated[e]) started[e] = 1;
    }
  }
  if (recording) {
    recorder.write(recording->path);
    std::fprintf(stderr, "eval tracking: trajectory %s (%d clips with their reference)\n",
                 recording->path.c_str(), recorded);
  }
  for (int c = 0; c < clips; ++c) finish_clip(sums[c], result.clips[c]);
  summarize(result);
  return result;
}

void summarize(TrackingEvaluation& evaluation) {
  const double clips = static_cast<double>(evaluation.clips.size());
  evaluation.success_rate = evaluation.g_mpjpe_mm = evaluation.g_rot_deg = evaluation.l_rot_deg = evaluation.j_norm = 0.0;
  for (const ClipTracking& clip : evaluation.clips) {
    evaluation.success_rate += clip.success ? 1.0 / clips : 0.0;
    evaluation.g_mpjpe_mm += clip.g_mpjpe_mm / clips;
    evaluation.g_rot_deg += clip.g_rot_deg / clips;
    evaluation.l_rot_deg += clip.l_rot_deg / clips;
    evaluation.j_norm += clip.j_norm / clips;
  }
}

TrackingEvaluation select_clips(const TrackingEvaluation& evaluation, const std::vector<int>& clips) {
  TrackingEvaluation part;
  part.failure = evaluation.failure;
  for (const int c : clips) part.clips.push_back(evaluation.clips.at(static_cast<size_t>(c)));
  summarize(part);
  return part;
}

}  // namespace mpyr::rl
