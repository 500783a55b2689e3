// Tracking evaluation of a policy file, its table and JSON.
#include "apps/tracking_eval.hpp"

#include <filesystem>
#include <stdexcept>

#include "apps/json_text.hpp"
#include "humanoid/clip_selection.hpp"
#include "nn/gemm_bf16.hpp"
#include "rl/gaussian_policy.hpp"
#include "rl/tracking_controller.hpp"

namespace mpyr::apps {

rl::PpoConfig config_for_checkpoint(const std::string& checkpoint, const std::optional<std::string>& override_path) {
  namespace fs = std::filesystem;
  const std::string path = override_path ? *override_path : (fs::path(checkpoint).parent_path() / "config.txt").string();
  if (!fs::exists(path)) throw std::runtime_error(path + ": the run's config.txt is missing (pass --config)");
  return rl::load_ppo_config(path);
}

rl::TrackingEvaluator make_tracking_evaluator(const TeacherOptions& options, uint64_t seed,
                                              std::shared_ptr<const humanoid::MotionLibrary> motions) {
  const engine::Model model = load_model(options.engine);
  rl::TrackingTaskConfig task;
  task.seed = seed;
  if (!motions) motions = load_motions(options.motions, model);
  return rl::TrackingEvaluator(model, std::move(motions), tracking_env_config(options, 1), task);
}

TrackingEvaluation evaluate_policy(const rl::TrackingEvaluator& evaluator, const nn::Checkpoint& policy_file,
                                   nn::MatmulPrecision precision, FailureRule failure,
                                   const std::optional<rl::TrackingRecording>& recording) {
  rl::GaussianPolicy policy = rl::GaussianPolicy::load(policy_file);
  if (precision == nn::MatmulPrecision::BF16 && !nn::bf16_gemm_available()) {
    std::fprintf(stderr, "eval tracking: this CPU has no native bf16 matmul; evaluating the policy in f32\n");
    precision = nn::MatmulPrecision::F32;
  }
  policy.set_matmul_precision(precision);
  policy.reserve(evaluator.clip_count());
  rl::PolicyTrackingController controller(policy);
  return evaluator.evaluate(controller, failure, recording);
}

TrackingEvaluation evaluate_tracking(const TrackingEvalRequest& request) {
  const rl::TrackingEvaluator evaluator = make_tracking_evaluator(request.options, request.config.seed, request.motions);
  std::optional<rl::TrackingRecording> recording;
  if (request.record_path)
    recording = rl::TrackingRecording{*request.record_path, request.record_clips, "eval tracking " + request.checkpoint};
  return evaluate_policy(evaluator,
                         request.policy != nullptr ? *request.policy : nn::Checkpoint::load(request.checkpoint),
                         request.precision ? *request.precision : request.config.matmul_precision, request.failure,
                         recording);
}

TrackingRows split_rows(const TrackingEvaluation& evaluation, const std::vector<int>& held_out) {
  if (held_out.empty()) return {};
  const int clips = static_cast<int>(evaluation.clips.size());
  return {{"training", rl::select_clips(evaluation, humanoid::complement_clips(held_out, clips))},
          {"held_out", rl::select_clips(evaluation, held_out)}};
}

std::vector<int> select_clip_indices(const std::string& selection, const humanoid::MotionLibrary& library,
                                     const std::vector<int>& held_out) {
  if (selection == "all") return humanoid::complement_clips({}, library.clip_count());
  if (selection == "training" || selection == "held-out") {
    if (held_out.empty())
      throw cli::UsageError("--clips " + selection + ": the motion set has no held-out split (give --held-out FILE)");
    return selection == "training" ? humanoid::complement_clips(held_out, library.clip_count()) : held_out;
  }
  try {
    return humanoid::parse_clip_list(selection, library, "--clips");
  } catch (const std::invalid_argument& error) {
    throw cli::UsageError(error.what());
  }
}

TrackingEvaluation append_eval_rows(const TrackingEvaluation& all, const std::vector<int>& held_out,
                                    const std::string& name, std::string& members) {
  const std::vector<int> training = humanoid::complement_clips(held_out, static_cast<int>(all.clips.size()));
  TrackingEvaluation row = rl::select_clips(all, training);
  members += (members.empty() ? "" : ", ") + json_string(name) + ": " + tracking_overall_json(row);
  if (!held_out.empty())
    members += ", " + json_string(name + "_held_out") + ": " + tracking_overall_json(rl::select_clips(all, held_out));
  return row;
}

std::string regression_json(const TrackingEvaluation& evaluation, const TrackingRows& rows) {
  const auto thresholds = [](const TrackingEvaluation& e) {
    const double one_clip = e.clips.empty() ? 0.0 : 1.0 / static_cast<double>(e.clips.size());
    char text[128];
    std::snprintf(text, sizeof(text), "\"min_success_rate\": %.10g, \"max_g_mpjpe_mm\": %.10g",
                  std::max(0.0, e.success_rate - one_clip - 1e-9), 1.25 * e.g_mpjpe_mm);
    return std::string(text);
  };
  std::string json = "{";
  json += thresholds(evaluation);
  for (const auto& [name, row] : rows) {
    json += ", ";
    json += json_string(name);
    json += ": {";
    json += thresholds(row);
    json += "}";
  }
  json += "}";
  return json;
}

std::string split_json(const std::string& file, const std::vector<int>& held_out, const humanoid::MotionLibrary& library) {
  if (held_out.empty()) return "null";
  std::string json = "{\"file\": ";
  json += json_string(file);
  json += ", \"held_out\": [";
  for (size_t i = 0; i < held_out.size(); ++i) {
    if (i) json += ", ";
    json += json_string(library.clip(held_out[i]).name);
  }
  json += "]}";
  return json;
}

std::string tracking_json(const TrackingEvaluation& r, const TrackingRows& rows) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "{\"overall\": {\"success_rate\": %.4f, \"g_mpjpe_mm\": %.2f, \"g_rot_deg\": %.3f, \"l_rot_deg\": %.3f, "
                "\"j_norm\": %.3f, \"clips\": %d, \"failure_rule\": \"%s\"}, ",
                r.success_rate, r.g_mpjpe_mm, r.g_rot_deg, r.l_rot_deg, r.j_norm, static_cast<int>(r.clips.size()),
                rl::failure_rule_name(r.failure));
  std::string out = buffer;
  for (const auto& [name, row] : rows) {
    out += json_string(name);
    out += ": ";
    out += tracking_overall_json(row);
    out += ", ";
  }
  out += "\"clips\": [";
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

void print_tracking_table(std::FILE* out, const TrackingEvaluation& r, const TrackingRows& rows) {
  std::fprintf(out, "%-12s %5s %6s %10s %9s %9s %8s\n", "clip", "succ", "steps", "g-mpjpe mm", "g-rot deg", "l-rot deg",
               "J_norm");
  for (const ClipTracking& c : r.clips) {
    std::fprintf(out, "%-12s %5s %6d %10.1f %9.2f %9.2f %8.2f\n", c.name.c_str(), c.success ? "yes" : "no", c.steps,
                 c.g_mpjpe_mm, c.g_rot_deg, c.l_rot_deg, c.j_norm);
  }
  std::fprintf(out, "%-12s %4.1f%% %6s %10.1f %9.2f %9.2f %8.2f   (failure: %s)\n", "overall",
               100.0 * r.success_rate, "", r.g_mpjpe_mm, r.g_rot_deg, r.l_rot_deg, r.j_norm, describe(r.failure));
  for (const auto& [name, row] : rows)
    std::fprintf(out, "%-12s %4.1f%% %6s %10.1f %9.2f %9.2f %8.2f   (%zu clips)\n", name.c_str(), 100.0 * row.success_rate,
                 "", row.g_mpjpe_mm, row.g_rot_deg, row.l_rot_deg, row.j_norm, row.clips.size());
}

}  // namespace mpyr::apps
