// `mpyr export pyramid`: a distillation run's level into the model directory the project commits
// (assets/models/pyramid/): pyramid.ckpt (every level so far, networks and normalisers only),
// level<L>.config.txt, level<L>.eval.json (the tracking table, PHC's rule, the encoder mean) and
// level<L>.manifest.json (run commands and commits, seed, iterations, env-steps, wall time, both
// failure rules, the posterior-sample evaluation, the teacher's table beside it, the regression
// thresholds of the CI check and, above level 1, the orderings against the level below), and the
// run's logs as level<L>.log.jsonl and level<L>.evals.jsonl so the curves can be plotted from the
// commit. With --format torch|onnx it instead writes an exported pyramid's networks as PyTorch
// state dicts and ONNX models (apps/pyramid_formats.hpp, docs/export.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli.hpp"
#include "apps/json_text.hpp"
#include "apps/provenance.hpp"
#include "apps/pyramid_formats.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "apps/training_run.hpp"
#include "humanoid/clip_selection.hpp"
#include "pyramid/distill_config.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

// Differences smaller than this fraction of the level below's figure are ties, not orderings. The
// levels are f32 and evaluate alike on this project's CPUs, so the margin only has to cover a
// GEMM library's rounding on another CPU, far below 0.5 % of a tracking error.
constexpr double kTieFraction = 0.005;

// +1 when `upper` is above `lower` by more than the tie margin, -1 below, 0 a tie.
int ordering(double upper, double lower) {
  const double margin = kTieFraction * std::max(std::abs(lower), 1e-9);
  return upper > lower + margin ? 1 : upper < lower - margin ? -1 : 0;
}

// The paper's table orderings of level L against level L-1, as the CI check reads them
// (tests/apps/pyramid_orderings_check.cmake): each metric's sign, 0 where they tie.
std::string orderings_json(int level, const TrackingEvaluation& upper,
                           const TrackingEvaluation& lower) {
  std::ostringstream out;
  out << "{\"versus_level\": " << level - 1 << ", \"tie_fraction\": " << kTieFraction
      << ", \"g_mpjpe_mm\": " << ordering(upper.g_mpjpe_mm, lower.g_mpjpe_mm)
      << ", \"g_rot_deg\": " << ordering(upper.g_rot_deg, lower.g_rot_deg)
      << ", \"l_rot_deg\": " << ordering(upper.l_rot_deg, lower.l_rot_deg)
      << ", \"j_norm\": " << ordering(upper.j_norm, lower.j_norm) << "}";
  return out.str();
}

// `--format torch,onnx` and the like: which formats, each named once.
void parse_formats(const std::string& text, PyramidFormatOptions& options) {
  std::istringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    bool* chosen = part == "torch" ? &options.torch : part == "onnx" ? &options.onnx : nullptr;
    if (chosen == nullptr || *chosen)
      throw cli::UsageError("export pyramid: --format expects torch, onnx or torch,onnx, got '" +
                            text + "'");
    *chosen = true;
  }
  if (!options.torch && !options.onnx)
    throw cli::UsageError("export pyramid: --format expects torch, onnx or torch,onnx, got '" +
                          text + "'");
}

std::vector<int> parse_levels(const std::string& text, int num_levels) {
  std::vector<int> levels;
  std::istringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const int level = part.size() == 1 && part[0] >= '1' && part[0] <= '9' ? part[0] - '0' : 0;
    const bool repeated = std::find(levels.begin(), levels.end(), level) != levels.end();
    if (level < 1 || level > num_levels || repeated)
      throw cli::UsageError("export pyramid: --levels expects distinct levels in [1, " +
                            std::to_string(num_levels) + "] of this pyramid, got '" + text + "'");
    levels.push_back(level);
  }
  return levels;
}

struct ExportOptions {
  std::string run, out, checkpoint, teacher = default_teacher_path();
  TeacherOptions options;  // its seed is also the format export's
  std::optional<std::string> format;
  std::string pyramid = default_pyramid_path(), levels;
  int reference_rows = 64;
};

// The options of one export only, refused beside the other's.
const std::vector<std::string> kRunExportOptions = {
    "run",   "checkpoint", "teacher", "motions",    "held-out", "envs",        "episode-steps",
    "model", "precision",  "threads", "gain-scale", "dt",       "max-contacts", "no-contacts", "no-self-collision"};
const std::vector<std::string> kFormatExportOptions = {"pyramid", "levels", "reference-rows"};

// The format export of an exported pyramid (or a run's checkpoint): no evaluation, no manifest
// of the training run, nothing written beside the pyramid itself.
int export_formats(const ExportOptions& o, const cli::Invocation& call) {
  PyramidFormatOptions options;
  parse_formats(*o.format, options);
  for (const std::string& name : kRunExportOptions) {
    if (!call.given(name)) continue;
    std::string message = "export pyramid: --format exports a pyramid (--pyramid DIR|FILE); --";
    message += name;
    message += name == "run" ? " is the model-directory export of a training run"
                             : " belongs to the model-directory export of a training run (--run)";
    throw cli::UsageError(message);
  }
  const std::string& path = o.pyramid;
  const std::string& out = o.out;
  const std::string& levels = o.levels;
  options.reference_rows = o.reference_rows;
  options.seed = o.options.engine.seed;
  if (out.empty()) throw cli::UsageError("export pyramid: give --out DIR");
  options.source = pyramid_checkpoint_path(path);
  options.command_line = call.command_line();
  pyramid::PyramidModel model = pyramid::PyramidModel::load(options.source);
  if (!levels.empty()) options.levels = parse_levels(levels, model.num_levels());
  const int networks = export_pyramid_formats(model, out, options);
  std::printf("exported %d networks of %s as %s%s%s to %s\n", networks, options.source.c_str(),
              options.torch ? "torch" : "", options.torch && options.onnx ? " and " : "",
              options.onnx ? "onnx" : "", out.c_str());
  return 0;
}

int export_pyramid(ExportOptions& o, const cli::Invocation& call) {
  if (o.format) return export_formats(o, call);
  for (const std::string& name : kFormatExportOptions) {
    if (!call.given(name)) continue;
    std::string message = "export pyramid: --";
    message += name;
    message += " belongs to the format export (--format)";
    throw cli::UsageError(message);
  }
  const std::string& run = o.run;
  const std::string& out = o.out;
  const std::string& chosen = o.checkpoint;
  const std::string& teacher_path = o.teacher;
  TeacherOptions& options = o.options;
  finish_teacher_options(options);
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

  const auto motions = load_motions(options.motions, load_model(options.engine));
  const std::vector<int> held_out = held_out_clips(options, *motions);
  const rl::TrackingEvaluator evaluator = make_tracking_evaluator(options, 1, motions);
  const TrackingEvaluation phc =
      evaluate_pyramid_level(evaluator, model, level, pyramid::LatentChoice::EncoderMean, FailureRule::Phc);
  const TrackingEvaluation strict =
      evaluate_pyramid_level(evaluator, model, level, pyramid::LatentChoice::EncoderMean, FailureRule::Strict);
  const TrackingRows rows = split_rows(phc, held_out);
  const TrackingEvaluation sampled =
      evaluate_pyramid_level(evaluator, model, level, pyramid::LatentChoice::PosteriorSample, FailureRule::Phc);
  rl::GaussianPolicy teacher = load_teacher(teacher_path);
  teacher.reserve(evaluator.clip_count());
  rl::PolicyTrackingController teacher_controller(teacher);
  const TrackingEvaluation teacher_eval = evaluator.evaluate(teacher_controller, FailureRule::Phc);
  // the orderings against the level below, over the training clips (every clip without a split)
  std::string orderings = "null";
  if (level > 1) {
    const std::vector<int> training = humanoid::complement_clips(held_out, evaluator.clip_count());
    orderings = orderings_json(
        level, rl::select_clips(phc, training),
        rl::select_clips(evaluate_pyramid_level(evaluator, model, level - 1, pyramid::LatentChoice::EncoderMean, FailureRule::Phc), training));
  }
  const std::vector<std::string> logs = copy_run_logs(run_dir.string(), out_dir.string(), prefix, "export pyramid");
  const std::string eval_json = tracking_json(phc, rows);
  std::ofstream(out_dir / (prefix + ".eval.json")) << eval_json << "\n";

  const RunTotals totals = load_run_totals(learner);
  std::ostringstream manifest;
  manifest.precision(10);
  manifest << "{\n  \"model\": \"pyramid level " << level << " ("
           << (level == 1 ? "pyramid/level1_distillation.hpp" : "pyramid/level_distillation.hpp")
           << ")\",\n"
           << "  \"files\": {\"pyramid\": \"pyramid.ckpt\", \"config\": \"" << prefix
           << ".config.txt\", \"eval\": \"" << prefix << ".eval.json\", \"logs\": [";
  for (size_t i = 0; i < logs.size(); ++i) manifest << (i ? ", " : "") << json_string(logs[i]);
  manifest << "]},\n"
           << "  \"teacher\": " << json_string(teacher_path) << ",\n"
           << "  \"source_run\": " << json_string(run)
           << ",\n  \"source_checkpoint\": " << json_string(checkpoint_path.string())
           << ",\n  \"invocations\": ";
  manifest << invocations_json(run);
  manifest << ",\n  \"exported_by\": {\"commit\": " << json_string(exporting_commit)
           << ", \"command\": " << json_string(call.command_line()) << "},\n"
           << "  \"seed\": " << config.seed
           << ",\n  \"iterations\": " << static_cast<long long>(iteration) << ",\n"
           << "  \"env_steps\": " << static_cast<long long>(totals.env_steps)
           << ",\n  \"wall_s\": " << totals.wall_s
           << ",\n  \"gain_scale\": " << options.engine.config.gain_scale << ",\n"
           << "  \"config\": " << json_string(pyramid::to_string(config)) << ",\n"
           << "  \"split\": " << split_json(options.held_out, held_out, *motions) << ",\n"
           << "  \"eval\": " << eval_json << ",\n"
           << "  \"eval_strict\": " << tracking_json(strict, split_rows(strict, held_out)) << ",\n"
           << "  \"eval_posterior_sample\": "
           << tracking_json(sampled, split_rows(sampled, held_out)) << ",\n"
           << "  \"teacher_eval\": "
           << tracking_json(teacher_eval, split_rows(teacher_eval, held_out)) << ",\n"
           << "  \"orderings\": " << orderings << ",\n"
           << "  \"regression\": " << regression_json(phc, rows) << "\n}\n";
  std::ofstream(out_dir / (prefix + ".manifest.json")) << manifest.str();
  std::printf("level %d, encoder mean:\n", level);
  print_tracking_table(stdout, phc, rows);
  print_tracking_table(stdout, strict, split_rows(strict, held_out));
  std::printf("level %d, posterior sample:\n", level);
  print_tracking_table(stdout, sampled);
  std::printf("teacher:\n");
  print_tracking_table(stdout, teacher_eval);
  std::printf("exported %s (iteration %lld, %.0f env-steps, %.0f s of training) to %s\n",
              run.c_str(), static_cast<long long>(iteration), totals.env_steps, totals.wall_s,
              out.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  cli::add_string(app, "run", o->run, "the distillation run (the model-directory export)", "DIR");
  cli::default_text(
      cli::add_string(app, "checkpoint", o->checkpoint, "the checkpoint exported", "FILE"),
      "DIR/checkpoint.ckpt");
  cli::add_string(app, "teacher", o->teacher, "the teacher evaluated beside the level", "DIR");
  cli::add_string(app, "out", o->out, "the directory written", "DIR");
  cli::add_optional(app, "format", o->format,
                    "instead, write a pyramid's networks as PyTorch state dicts and/or ONNX "
                    "models with a reference batch (docs/export.md)",
                    "torch|onnx|torch,onnx");
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid of --format", "DIR|FILE");
  cli::default_text(
      cli::add_string(app, "levels", o->levels, "the levels --format writes", "L,..."),
      "every level");
  cli::add_int(app, "reference-rows", o->reference_rows, 0, 1 << 16,
               "rows of the --format reference batch (0: none)");
  add_teacher_options(app, o->options, 0);  // --seed: also the reference batch's
  return [o](const cli::Invocation& call) { return export_pyramid(*o, call); };
}

const cli::Registrar registrar(
    {"export pyramid",
     "write a distillation run's pyramid, config, evaluation and manifest to a model directory; "
     "with --format, a pyramid's encoders, priors and decoders as PyTorch state dicts and ONNX "
     "models with a reference batch (docs/export.md)",
     setup});

}  // namespace
}  // namespace mpyr::apps
