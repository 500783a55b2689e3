// `mpyr eval tracking`: the paper's tracking table for a teacher checkpoint (apps/tracking_eval.hpp)
// or a pyramid level (--pyramid, the level's encoder mean as the tracking latent controller).
// With --min-success / --max-g-mpjpe it also checks the result of the clips --clips chose (exit
// status 1 when it misses), which the CI regression tests of the committed models use. With a
// held-out split the table adds training and held-out rows.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/tracking_eval.hpp"

namespace mpyr::apps {
namespace {

struct EvalOptions {
  TrackingEvalRequest request;
  std::optional<std::string> pyramid_path, config_override;
  int level = 1;
  std::string latent = "mean", failure = "phc", matmul = "run", clips = "all";
  bool json = false;
  double min_success = 0.0, max_g_mpjpe = 1e30;
};

int eval_tracking(EvalOptions& o) {
  TrackingEvalRequest& request = o.request;
  const auto& pyramid_path = o.pyramid_path;
  const int level = o.level;
  const std::string& latent = o.latent;
  const bool json = o.json;
  const auto& config_override = o.config_override;
  const double min_success = o.min_success;
  const double max_g_mpjpe = o.max_g_mpjpe;
  request.failure = o.failure == "phc" ? FailureRule::Phc : FailureRule::Strict;
  if (o.matmul != "run")
    request.precision = o.matmul == "f32" ? nn::MatmulPrecision::F32 : nn::MatmulPrecision::BF16;
  const std::string& clips = o.clips;
  finish_teacher_options(request.options);
  if (request.checkpoint.empty() == !pyramid_path.has_value())
    throw cli::UsageError("eval tracking: give --checkpoint FILE (a policy) or --pyramid DIR --level L");
  // the clips shown and checked, resolved before the evaluation so that a wrong name fails at once
  const auto library = load_motions(request.options.motions, load_model(request.options.engine));
  const std::vector<int> held_out = held_out_clips(request.options, *library);
  const std::vector<int> chosen = select_clip_indices(clips, *library, held_out);
  request.motions = library;
  TrackingEvaluation result;
  if (pyramid_path) {
    const std::string path = pyramid_checkpoint_path(*pyramid_path);
    pyramid::PyramidModel model = pyramid::PyramidModel::load(path);
    if (request.precision) model.set_matmul_precision(*request.precision);
    const rl::TrackingEvaluator evaluator = make_tracking_evaluator(request.options, 1, library);
    std::optional<rl::TrackingRecording> recording;
    if (request.record_path)
      recording = rl::TrackingRecording{*request.record_path, request.record_clips,
                                        "pyramid level " + std::to_string(level) + " " + path};
    result = evaluate_pyramid_level(evaluator, model, level,
                                    latent == "sample"  ? pyramid::LatentChoice::PosteriorSample
                                    : latent == "prior" ? pyramid::LatentChoice::PriorMean
                                                        : pyramid::LatentChoice::EncoderMean,
                                    request.failure, recording);
  } else {
    request.config = config_for_checkpoint(request.checkpoint, config_override);
    result = evaluate_tracking(request);
  }
  const TrackingRows rows = clips == "all" ? split_rows(result, held_out) : TrackingRows{};
  if (clips != "all") result = rl::select_clips(result, chosen);
  if (json) {
    std::printf("%s\n", tracking_json(result, rows).c_str());
  } else {
    print_tracking_table(stdout, result, rows);
  }
  int status = 0;
  if (result.success_rate < min_success) {
    std::fprintf(stderr, "eval tracking: success rate %.4f is below the required %.4f\n", result.success_rate, min_success);
    status = 1;
  }
  if (result.g_mpjpe_mm > max_g_mpjpe) {
    std::fprintf(stderr, "eval tracking: E_g-mpjpe %.2f mm is above the allowed %.2f mm\n", result.g_mpjpe_mm, max_g_mpjpe);
    status = 1;
  }
  return status;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  TrackingEvalRequest& request = o->request;
  cli::add_string(app, "checkpoint", request.checkpoint, "the policy to evaluate (a teacher)",
                  "FILE");
  cli::default_text(
      cli::add_optional(app, "config", o->config_override, "the policy's run config", "FILE"),
      "the config.txt beside the checkpoint");
  cli::add_optional(app, "pyramid", o->pyramid_path, "evaluate a level of this pyramid instead",
                    "DIR|FILE");
  cli::add_int(app, "level", o->level, 1, 3, "the pyramid's level");
  cli::add_choice(app, "latent", o->latent, {"mean", "sample", "prior"},
                  "the level's latent: encoder mean, posterior sample, or the prior's mean (no "
                  "reference: what the state alone tracks)");
  cli::add_choice(app, "failure", o->failure, {"phc", "strict"},
                  "the failure rule: mean body distance > 0.5 m, or any body > 0.25 m");
  cli::add_string(app, "clips", o->clips,
                  "the clips shown and checked: all, training, held-out or NAME,NAME...", "CLIPS");
  cli::add_number(app, "min-success", o->min_success, 0.0, 1.0,
                  "exit with status 1 when the success rate is below this");
  cli::add_number(app, "max-g-mpjpe", o->max_g_mpjpe, 0.0, 1e30,
                  "exit with status 1 when E_g-mpjpe (mm) is above this");
  cli::add_choice(app, "matmul", o->matmul, {"run", "f32", "bf16"},
                  "the policy's GEMM precision (run: its config's)");
  cli::add_flag(app, "json", o->json, "print the table as one JSON object");
  cli::add_optional(app, "record", request.record_path, "record the first clips (a trajectory)",
                    "FILE.traj");
  cli::add_int(app, "record-clips", request.record_clips, 1, 1 << 16, "clips recorded");
  add_teacher_options(app, request.options, 0);
  return [o](const cli::Invocation&) { return eval_tracking(*o); };
}

const cli::Registrar registrar(
    {"eval tracking",
     "the paper's tracking table (Succ, E_g-mpjpe, E_g-rot, E_l-rot, J_norm) per clip and overall",
     setup});

}  // namespace
}  // namespace mpyr::apps
