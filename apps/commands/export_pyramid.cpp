// `mpyr export pyramid`: a distillation run's level into the model directory the project commits
// (assets/models/pyramid/): pyramid.ckpt (every level so far, networks and normalisers only),
// level<L>.config.txt, level<L>.eval.json (the tracking table, PHC's rule, the encoder mean) and
// level<L>.manifest.json (run commands and commits, seed, iterations, env-steps, wall time, both
// failure rules, the posterior-sample evaluation, the teacher's table beside it, and the regression
// thresholds of the CI check).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/cli.hpp"
#include "apps/json_text.hpp"
#include "apps/provenance.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "apps/training_run.hpp"
#include "pyramid/distill_config.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

int export_pyramid(cli::Args& args) {
  const std::string run = args.get_string("run", "");
  const std::string out = args.get_string("out", "");
  const std::string chosen = args.get_string("checkpoint", "");
  const std::string teacher_path = args.get_string("teacher", default_teacher_path());
  const TeacherOptions options = parse_teacher_options(args, 0);
  args.finish();
  if (run.empty() || out.empty())
    throw cli::UsageError("export pyramid: give --run DIR and --out DIR");
  const fs::path run_dir(run), out_dir(out);
  const std::string exporting_commit = source_commit();  // before files are replaced
  const pyramid::DistillConfig config =
      pyramid::load_distill_config((run_dir / "config.txt").string());
  const fs::path checkpoint_path = chosen.empty() ? run_dir / "checkpoint.ckpt" : fs::path(chosen);
  const nn::Checkpoint learner = nn::Checkpoint::load(checkpoint_path);
  pyramid::PyramidModel model = pyramid::PyramidModel::load(learner);
  const int level = config.level;
  double iteration = 0.0;
  learner.get("distill.iteration", {1}, std::span<double>(&iteration, 1));

  fs::create_directories(out_dir);
  model.save(out_dir / "pyramid.ckpt");
  const std::string prefix = "level" + std::to_string(level);
  std::ofstream(out_dir / (prefix + ".config.txt")) << pyramid::to_string(config);

  const rl::TrackingEvaluator evaluator = make_tracking_evaluator(options, 1);
  const TrackingEvaluation phc =
      evaluate_pyramid_level(evaluator, model, level, false, FailureRule::Phc);
  const TrackingEvaluation strict =
      evaluate_pyramid_level(evaluator, model, level, false, FailureRule::Strict);
  const TrackingEvaluation sampled =
      evaluate_pyramid_level(evaluator, model, level, true, FailureRule::Phc);
  rl::GaussianPolicy teacher = load_teacher(teacher_path);
  teacher.reserve(evaluator.clip_count());
  rl::PolicyTrackingController teacher_controller(teacher);
  const TrackingEvaluation teacher_eval = evaluator.evaluate(teacher_controller, FailureRule::Phc);
  const std::string eval_json = tracking_json(phc);
  std::ofstream(out_dir / (prefix + ".eval.json")) << eval_json << "\n";

  // a fresh machine must still reach: one clip of ten may fail more, the error may grow by a
  // quarter
  const double one_clip = phc.clips.empty() ? 0.0 : 1.0 / static_cast<double>(phc.clips.size());
  const double min_success = std::max(0.0, phc.success_rate - one_clip - 1e-9);
  const double max_g_mpjpe = 1.25 * phc.g_mpjpe_mm;
  const RunTotals totals = load_run_totals(learner);
  std::ostringstream manifest;
  manifest.precision(10);
  manifest << "{\n  \"model\": \"pyramid level " << level
           << " (pyramid/level1_distillation.hpp)\",\n"
           << "  \"files\": {\"pyramid\": \"pyramid.ckpt\", \"config\": \"" << prefix
           << ".config.txt\", \"eval\": \"" << prefix << ".eval.json\"},\n"
           << "  \"teacher\": " << json_string(teacher_path) << ",\n"
           << "  \"source_run\": " << json_string(run)
           << ",\n  \"source_checkpoint\": " << json_string(checkpoint_path.string())
           << ",\n  \"invocations\": ";
  manifest << invocations_json(run);
  manifest << ",\n  \"exported_by\": {\"commit\": " << json_string(exporting_commit)
           << ", \"command\": " << json_string(args.command_line()) << "},\n"
           << "  \"seed\": " << config.seed
           << ",\n  \"iterations\": " << static_cast<long long>(iteration) << ",\n"
           << "  \"env_steps\": " << static_cast<long long>(totals.env_steps)
           << ",\n  \"wall_s\": " << totals.wall_s
           << ",\n  \"gain_scale\": " << options.engine.config.gain_scale << ",\n"
           << "  \"config\": " << json_string(pyramid::to_string(config)) << ",\n"
           << "  \"eval\": " << eval_json << ",\n"
           << "  \"eval_strict\": " << tracking_json(strict) << ",\n"
           << "  \"eval_posterior_sample\": " << tracking_json(sampled) << ",\n"
           << "  \"teacher_eval\": " << tracking_json(teacher_eval) << ",\n"
           << "  \"regression\": {\"min_success_rate\": " << min_success
           << ", \"max_g_mpjpe_mm\": " << max_g_mpjpe << "}\n}\n";
  std::ofstream(out_dir / (prefix + ".manifest.json")) << manifest.str();
  std::printf("level %d, encoder mean:\n", level);
  print_tracking_table(stdout, phc);
  print_tracking_table(stdout, strict);
  std::printf("level %d, posterior sample:\n", level);
  print_tracking_table(stdout, sampled);
  std::printf("teacher:\n");
  print_tracking_table(stdout, teacher_eval);
  std::printf("exported %s (iteration %lld, %.0f env-steps, %.0f s of training) to %s\n",
              run.c_str(), static_cast<long long>(iteration), totals.env_steps, totals.wall_s,
              out.c_str());
  return 0;
}

const cli::Registrar registrar(
    {"export pyramid",
     "--run DIR [--checkpoint FILE (default DIR/checkpoint.ckpt)] --out DIR [--teacher DIR] "
     "[--motions SET] "
     "[--gain-scale G] [--threads T]",
     "write a distillation run's pyramid, config, evaluation and manifest to a model directory",
     export_pyramid});

}  // namespace
}  // namespace mpyr::apps
