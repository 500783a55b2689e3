// Tracking evaluation: deterministic rollouts of every clip and the paper's tracking metrics.
#include "apps/tracking_eval.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "apps/json_text.hpp"
#include "engine/trajectory.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/tracking_metrics.hpp"
#include "humanoid/trajectory_poses.hpp"
#include "nn/gemm_bf16.hpp"
#include "rl/ppo.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::apps {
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

rl::PpoConfig config_for_checkpoint(const std::string& checkpoint, const std::optional<std::string>& override_path) {
  namespace fs = std::filesystem;
  const std::string path = override_path ? *override_path : (fs::path(checkpoint).parent_path() / "config.txt").string();
  if (!fs::exists(path)) throw std::runtime_error(path + ": the run's config.txt is missing (pass --config)");
  return rl::load_ppo_config(path);
}

TrackingEvaluation evaluate_tracking(const TrackingEvalRequest& request) {
  TeacherOptions options = request.options;
  const engine::Model model = load_model(options.engine);
  auto motions = load_motions(options.motions, model);
  const int clips = motions->clip_count();
  rl::TrackingTaskConfig task_config;
  task_config.keep_scored_frames = true;
  task_config.reward = failure_config(request.failure);
  for (int c = 0; c < clips; ++c) task_config.fixed_clips.push_back(c);
  auto task = std::make_shared<rl::TrackingTask>(model, motions, task_config);
  double longest = 0.0;
  for (int c = 0; c < clips; ++c) longest = std::max(longest, motions->duration(c));
  options.max_episode_steps = static_cast<int>(longest * 30.0) + 2;
  rl::HumanoidEnv env(model, tracking_env_config(options, clips), task);
  rl::PpoConfig config = request.config;
  if (request.precision) config.matmul_precision = *request.precision;
  if (config.matmul_precision == nn::MatmulPrecision::BF16 && !nn::bf16_gemm_available()) {
    std::fprintf(stderr, "eval tracking: this CPU has no native bf16 matmul; evaluating the policy in f32\n");
    config.matmul_precision = nn::MatmulPrecision::F32;
  }
  rl::Ppo policy(env.obs_dim(), env.action_dim(), clips, config);
  if (request.policy != nullptr) {
    policy.load_policy(*request.policy);
  } else {
    policy.load_policy(nn::Checkpoint::load(request.checkpoint));
  }

  TrackingEvaluation result;
  result.failure = request.failure;
  result.clips.resize(static_cast<size_t>(clips));
  std::vector<ClipSums> sums(static_cast<size_t>(clips));
  for (int c = 0; c < clips; ++c) result.clips[c].name = motions->clip(c).name;
  std::vector<uint8_t> finished(clips, 0);
  std::vector<double> previous_velocity(static_cast<size_t>(clips) * humanoid::kHingeCount, 0.0);
  std::vector<float> actions(static_cast<size_t>(clips) * env.action_dim());
  // recording: the first clips' rollouts with their reference as a ghost and the reward channel
  const int recorded = std::min(request.record_clips, clips);
  engine::TrajectoryRecorder recorder(model, recorded, 1.0 / 30.0);
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  std::vector<float> ghost(static_cast<size_t>(recorded) * model.nbody() * 7);
  if (request.record_path) {
    std::vector<std::string> labels;
    for (int e = 0; e < recorded; ++e) labels.push_back(result.clips[e].name);
    recorder.set_env_labels(labels);
    recorder.set_label("eval tracking " + request.checkpoint);
  }
  rl::VecEnvStep step = env.reset(request.config.seed);
  int remaining = clips;
  while (remaining > 0) {
    policy.act_deterministic(step.observations.data(), clips, actions.data());
    step = env.step(actions.data());
    const auto& humanoid = task->last_humanoid();
    const auto& reference = task->last_reference();
    if (request.record_path) {
      recorder.capture(env.state());
      humanoid::trajectory_poses(model, layout, reference, recorded, ghost);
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
        if (clip.steps > 0) s.j_norm += std::fabs(v - previous) * 30.0;
        previous = v;
      }
      if (clip.steps > 0) s.j_samples += humanoid::kHingeCount;
      clip.steps += 1;
      if (step.terminated[e] || step.truncated[e]) {
        clip.success = !step.terminated[e];
        finished[e] = 1;
        --remaining;
      }
    }
  }
  if (request.record_path) {
    recorder.write(*request.record_path);
    std::fprintf(stderr, "eval tracking: trajectory %s (%d clips with their reference)\n",
                 request.record_path->c_str(), recorded);
  }
  for (int c = 0; c < clips; ++c) {
    ClipTracking& clip = result.clips[c];
    finish_clip(sums[c], clip);
    result.success_rate += clip.success ? 1.0 / clips : 0.0;
    result.g_mpjpe_mm += clip.g_mpjpe_mm / clips;
    result.g_rot_deg += clip.g_rot_deg / clips;
    result.l_rot_deg += clip.l_rot_deg / clips;
    result.j_norm += clip.j_norm / clips;
  }
  return result;
}

std::string tracking_json(const TrackingEvaluation& r) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "{\"overall\": {\"success_rate\": %.4f, \"g_mpjpe_mm\": %.2f, \"g_rot_deg\": %.3f, \"l_rot_deg\": %.3f, "
                "\"j_norm\": %.3f, \"clips\": %d, \"failure_rule\": \"%s\"}, \"clips\": [",
                r.success_rate, r.g_mpjpe_mm, r.g_rot_deg, r.l_rot_deg, r.j_norm, static_cast<int>(r.clips.size()),
                r.failure == FailureRule::Phc ? "phc" : "strict");
  std::string out = buffer;
  for (size_t c = 0; c < r.clips.size(); ++c) {
    const ClipTracking& clip = r.clips[c];
    std::snprintf(buffer, sizeof(buffer),
                  "%s{\"name\": %s, \"success\": %s, \"steps\": %d, \"g_mpjpe_mm\": %.2f, \"g_rot_deg\": %.3f, "
                  "\"l_rot_deg\": %.3f, \"j_norm\": %.3f}",
                  c ? ", " : "", json_string(clip.name).c_str(), clip.success ? "true" : "false", clip.steps,
                  clip.g_mpjpe_mm, clip.g_rot_deg, clip.l_rot_deg, clip.j_norm);
    out += buffer;
  }
  return out + "]}";
}

std::string tracking_overall_json(const TrackingEvaluation& r) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "{\"success_rate\": %.4f, \"g_mpjpe_mm\": %.2f, \"g_rot_deg\": %.3f, \"l_rot_deg\": %.3f, "
                "\"j_norm\": %.3f}",
                r.success_rate, r.g_mpjpe_mm, r.g_rot_deg, r.l_rot_deg, r.j_norm);
  return buffer;
}

void print_tracking_table(std::FILE* out, const TrackingEvaluation& r) {
  std::fprintf(out, "%-12s %5s %6s %10s %9s %9s %8s\n", "clip", "succ", "steps", "g-mpjpe mm", "g-rot deg", "l-rot deg",
               "J_norm");
  for (const ClipTracking& c : r.clips) {
    std::fprintf(out, "%-12s %5s %6d %10.1f %9.2f %9.2f %8.2f\n", c.name.c_str(), c.success ? "yes" : "no", c.steps,
                 c.g_mpjpe_mm, c.g_rot_deg, c.l_rot_deg, c.j_norm);
  }
  std::fprintf(out, "%-12s %4.1f%% %6s %10.1f %9.2f %9.2f %8.2f   (failure: %s)\n", "overall",
               100.0 * r.success_rate, "", r.g_mpjpe_mm, r.g_rot_deg, r.l_rot_deg, r.j_norm, describe(r.failure));
}

}  // namespace mpyr::apps
