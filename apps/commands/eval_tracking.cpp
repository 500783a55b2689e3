// `mpyr eval tracking`: the paper's tracking table for a teacher checkpoint (apps/tracking_eval.hpp)
// or a pyramid level (--pyramid, the level's encoder mean as the tracking latent controller).
// With --min-success / --max-g-mpjpe it also checks the result of the clips --clips chose (exit
// status 1 when it misses), which the CI regression tests of the committed models use. With a
// held-out split the table adds training and held-out rows.
#include <cstdio>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/tracking_eval.hpp"

namespace mpyr::apps {
namespace {

int eval_tracking(cli::Args& args) {
  TrackingEvalRequest request;
  request.checkpoint = args.get_string("checkpoint", "");
  const auto pyramid_path = args.get_optional("pyramid");
  const int level = static_cast<int>(args.get_int("level", 1, 1, 3));
  const std::string latent = args.get_choice("latent", "mean", {"mean", "sample"});
  const bool json = args.flag("json");
  const auto config_override = args.get_optional("config");
  request.record_path = args.get_optional("record");
  request.record_clips = static_cast<int>(args.get_int("record-clips", 4, 1, 1 << 16));
  const double min_success = args.get_double("min-success", 0.0, 0.0, 1.0);
  const double max_g_mpjpe = args.get_double("max-g-mpjpe", 1e30, 0.0, 1e30);
  request.failure = args.get_choice("failure", "phc", {"phc", "strict"}) == "phc" ? FailureRule::Phc : FailureRule::Strict;
  const std::string matmul = args.get_choice("matmul", "run", {"run", "f32", "bf16"});
  if (matmul != "run") request.precision = matmul == "f32" ? nn::MatmulPrecision::F32 : nn::MatmulPrecision::BF16;
  const std::string clips = args.get_string("clips", "all");
  request.options = parse_teacher_options(args, 0);
  args.finish();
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
    result = evaluate_pyramid_level(evaluator, model, level, latent == "sample", request.failure, recording);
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

const cli::Registrar registrar(
    {"eval tracking",
     "--checkpoint FILE [--config FILE] | --pyramid DIR [--level L (1)] [--latent mean|sample (encoder mean | posterior sample)] [--motions SET] [--json] [--record FILE.traj [--record-clips K]] "
     "[--failure phc|strict (mean body distance > 0.5 m | any body > 0.25 m)] [--min-success R] "
     "[--max-g-mpjpe MM] [--clips all|training|held-out|NAME,NAME... (the clips shown and checked; all)] [--held-out FILE|none] [--matmul run|f32|bf16 (the policy's GEMM precision; run: its config's)] "
     "[--threads T] [--gain-scale G]",
     "the paper's tracking table (Succ, E_g-mpjpe, E_g-rot, E_l-rot, J_norm) per clip and overall", eval_tracking});

}  // namespace
}  // namespace mpyr::apps
