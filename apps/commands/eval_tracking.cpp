// `mpyr eval tracking`: the paper's tracking table for a teacher checkpoint. Every clip is played
// once from its start by one env with the policy's mean action; per clip and overall: Succ (no
// termination before the clip ends), E_g-mpjpe (mm), E_g-rot and E_l-rot (deg), and J_norm, the
// mean absolute hinge acceleration (rad/s^2, from hinge velocities at 30 Hz; lower is smoother).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/teacher_setup.hpp"
#include "engine/trajectory.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/tracking_metrics.hpp"
#include "humanoid/trajectory_poses.hpp"
#include "rl/ppo.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::apps {
namespace {

struct ClipResult {
  std::string name;
  bool success = false;
  int steps = 0;
  double g_mpjpe = 0.0, g_rot = 0.0, l_rot = 0.0, j_norm = 0.0;  // sums until divided
  int j_samples = 0;
};

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

int eval_tracking(cli::Args& args) {
  const std::string checkpoint_path = args.get_string("checkpoint", "");
  const bool json = args.flag("json");
  const auto config_override = args.get_optional("config");
  const auto record_path = args.get_optional("record");
  const int record_clips = static_cast<int>(args.get_int("record-clips", 4, 1, 1 << 16));
  TeacherOptions options = parse_teacher_options(args, 0);
  args.finish();
  if (checkpoint_path.empty()) throw cli::UsageError("eval tracking: give --checkpoint FILE");
  namespace fs = std::filesystem;
  const std::string config_path =
      config_override ? *config_override : (fs::path(checkpoint_path).parent_path() / "config.txt").string();
  if (!fs::exists(config_path)) {
    throw std::runtime_error(config_path + ": the run's config.txt is missing (pass --config)");
  }
  const rl::PpoConfig config = rl::load_ppo_config(config_path);

  const engine::Model model = load_model(options.engine);
  auto motions = load_motions(options.motions, model);
  const int clips = motions->clip_count();
  rl::TrackingTaskConfig task_config;
  task_config.keep_scored_frames = true;
  for (int c = 0; c < clips; ++c) task_config.fixed_clips.push_back(c);
  auto task = std::make_shared<rl::TrackingTask>(model, motions, task_config);
  double longest = 0.0;
  for (int c = 0; c < clips; ++c) longest = std::max(longest, motions->duration(c));
  options.max_episode_steps = static_cast<int>(longest * 30.0) + 2;
  rl::HumanoidEnv env(model, tracking_env_config(options, clips), task);
  rl::Ppo policy(env.obs_dim(), env.action_dim(), clips, config);
  policy.load_learner(nn::Checkpoint::load(checkpoint_path));

  std::vector<ClipResult> results(clips);
  for (int c = 0; c < clips; ++c) results[c].name = motions->clip(c).name;
  std::vector<uint8_t> finished(clips, 0);
  std::vector<double> previous_velocity(static_cast<size_t>(clips) * 69, 0.0);
  std::vector<float> actions(static_cast<size_t>(clips) * env.action_dim());
  // --record: the first clips' rollouts with their reference as a ghost and the reward channel
  const int recorded = std::min(record_clips, clips);
  engine::TrajectoryRecorder recorder(model, recorded, 1.0 / 30.0);
  const humanoid::HingeLayout layout = humanoid::HingeLayout::build(model);
  std::vector<float> ghost(static_cast<size_t>(recorded) * model.nbody() * 7);
  if (record_path) {
    std::vector<std::string> labels;
    for (int e = 0; e < recorded; ++e) labels.push_back(results[e].name);
    recorder.set_env_labels(labels);
    recorder.set_label("eval tracking " + checkpoint_path);
  }
  rl::VecEnvStep step = env.reset(config.seed);
  int remaining = clips;
  while (remaining > 0) {
    policy.act_deterministic(step.observations.data(), clips, actions.data());
    step = env.step(actions.data());
    const auto& humanoid = task->last_humanoid();
    const auto& reference = task->last_reference();
    if (record_path) {
      recorder.capture(env.state());
      humanoid::trajectory_poses(model, layout, reference, recorded, ghost);
      recorder.capture_reference("reference", ghost);
      recorder.capture_channel("reward", std::span<const float>(step.rewards.data(), recorded));
    }
    for (int e = 0; e < clips; ++e) {
      if (finished[e]) continue;
      ClipResult& r = results[e];
      const humanoid::TrackingErrors errors = humanoid::tracking_errors(humanoid, reference, e);
      r.g_mpjpe += errors.global_position;
      r.g_rot += errors.global_rotation;
      r.l_rot += errors.local_rotation;
      for (int h = 0; h < 69; ++h) {
        const double v = humanoid.at(humanoid.hinge_velocity, h, e);
        if (r.steps > 0) r.j_norm += std::fabs(v - previous_velocity[static_cast<size_t>(e) * 69 + h]) * 30.0;
        previous_velocity[static_cast<size_t>(e) * 69 + h] = v;
      }
      if (r.steps > 0) r.j_samples += 69;
      r.steps += 1;
      if (step.terminated[e] || step.truncated[e]) {
        r.success = !step.terminated[e];
        finished[e] = 1;
        --remaining;
      }
    }
  }

  if (record_path) {
    recorder.write(*record_path);
    std::fprintf(stderr, "eval tracking: trajectory %s (%d clips with their reference)\n", record_path->c_str(), recorded);
  }
  const double to_deg = 180.0 / std::numbers::pi;
  double success = 0, g_mpjpe = 0, g_rot = 0, l_rot = 0, j_norm = 0;
  for (ClipResult& r : results) {
    r.g_mpjpe = 1000.0 * r.g_mpjpe / r.steps;
    r.g_rot = to_deg * r.g_rot / r.steps;
    r.l_rot = to_deg * r.l_rot / r.steps;
    r.j_norm = r.j_samples ? r.j_norm / r.j_samples : 0.0;
    success += r.success;
    g_mpjpe += r.g_mpjpe;
    g_rot += r.g_rot;
    l_rot += r.l_rot;
    j_norm += r.j_norm;
  }
  const double n = clips;
  if (json) {
    std::printf("{\"overall\": {\"success_rate\": %.4f, \"g_mpjpe_mm\": %.2f, \"g_rot_deg\": %.3f, \"l_rot_deg\": %.3f, "
                "\"j_norm\": %.3f, \"clips\": %d}, \"clips\": [",
                success / n, g_mpjpe / n, g_rot / n, l_rot / n, j_norm / n, clips);
    for (int c = 0; c < clips; ++c) {
      const ClipResult& r = results[c];
      std::printf("%s{\"name\": \"%s\", \"success\": %s, \"steps\": %d, \"g_mpjpe_mm\": %.2f, \"g_rot_deg\": %.3f, "
                  "\"l_rot_deg\": %.3f, \"j_norm\": %.3f}",
                  c ? ", " : "", json_escape(r.name).c_str(), r.success ? "true" : "false", r.steps, r.g_mpjpe, r.g_rot,
                  r.l_rot, r.j_norm);
    }
    std::printf("]}\n");
  } else {
    std::printf("%-12s %5s %6s %10s %9s %9s %8s\n", "clip", "succ", "steps", "g-mpjpe mm", "g-rot deg", "l-rot deg", "J_norm");
    for (const ClipResult& r : results) {
      std::printf("%-12s %5s %6d %10.1f %9.2f %9.2f %8.2f\n", r.name.c_str(), r.success ? "yes" : "no", r.steps,
                  r.g_mpjpe, r.g_rot, r.l_rot, r.j_norm);
    }
    std::printf("%-12s %4.1f%% %6s %10.1f %9.2f %9.2f %8.2f\n", "overall", 100.0 * success / n, "", g_mpjpe / n,
                g_rot / n, l_rot / n, j_norm / n);
  }
  return 0;
}

const cli::Registrar registrar({"eval tracking",
                                "--checkpoint FILE [--config FILE] [--motions SET] [--json] [--record FILE.traj [--record-clips K]] [--threads T] [--gain-scale G]",
                                "the paper's tracking table (Succ, E_g-mpjpe, E_g-rot, E_l-rot, J_norm) per clip and overall",
                                eval_tracking});

}  // namespace
}  // namespace mpyr::apps
