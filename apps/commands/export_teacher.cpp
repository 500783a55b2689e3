// `mpyr export teacher`: turns a teacher run into a shippable model directory — policy.ckpt (the
// actor and observation statistics only), config.txt, eval.json (the tracking evaluation of the
// exported policy) and manifest.json (run commands and commits, seed, iterations, samples, wall
// time, the evaluation (PHC's rule, and the 0.25 m training rule as eval_strict) with training and
// held-out rows when the motion set has a split, and the regression thresholds the CI tests of the
// committed teacher use, overall and per row).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "apps/cli.hpp"
#include "apps/json_text.hpp"
#include "apps/provenance.hpp"
#include "apps/tracking_eval.hpp"
#include "apps/training_run.hpp"
#include "humanoid/tracking.hpp"
#include "nn/checkpoint.hpp"
#include "rl/gaussian_policy.hpp"
#include "rl/ppo_config.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string run, out, checkpoint;
  TrackingEvalRequest request;
};

int export_teacher(ExportOptions& o, const cli::Invocation& call) {
  const std::string& run = o.run;
  const std::string& out = o.out;
  const std::string& chosen = o.checkpoint;
  TrackingEvalRequest& request = o.request;
  finish_teacher_options(request.options);
  if (run.empty() || out.empty()) throw cli::UsageError("export teacher: give --run DIR and --out DIR");
  const fs::path run_dir(run), out_dir(out);
  // before anything is written: replacing a committed export must not mark the tree dirty
  const std::string exporting_commit = source_commit();
  const rl::PpoConfig config = rl::load_ppo_config((run_dir / "config.txt").string());
  // the run's latest checkpoint unless another of its checkpoints (e.g. best.ckpt) is chosen
  const fs::path checkpoint_path = chosen.empty() ? run_dir / "checkpoint.ckpt" : fs::path(chosen);
  const nn::Checkpoint learner = nn::Checkpoint::load(checkpoint_path);

  const double iteration = export_policy_checkpoint(learner, out);
  std::ofstream(out_dir / "config.txt") << rl::to_string(config);
  const std::vector<std::string> logs = copy_run_logs(run, out, "", "export teacher");

  request.checkpoint = (out_dir / "policy.ckpt").string();
  request.config = config;
  const auto motions = load_motions(request.options.motions, load_model(request.options.engine));
  request.motions = motions;
  const TrackingEvaluation evaluation = evaluate_tracking(request);
  // with a held-out split: training and held-out rows, each with its own thresholds
  const std::vector<int> held_out = held_out_clips(request.options, *motions);
  const TrackingRows rows = split_rows(evaluation, held_out);
  const std::string eval_json = tracking_json(evaluation, rows);
  std::ofstream(out_dir / "eval.json") << eval_json << "\n";
  request.failure = FailureRule::Strict;  // the training rule
  const TrackingEvaluation strict = evaluate_tracking(request);
  const TrackingRows strict_rows = split_rows(strict, held_out);

  const RunTotals totals = load_run_totals(learner);
  std::ostringstream manifest;
  manifest.precision(10);
  std::string log_files;
  for (const std::string& name : logs) log_files += ", " + json_string(name.substr(0, name.find('.'))) + ": " + json_string(name);
  manifest << "{\n  \"model\": \"motion-tracking teacher (PPO, rl/tracking_task.hpp)\",\n"
           << "  \"files\": {\"policy\": \"policy.ckpt\", \"config\": \"config.txt\", \"eval\": \"eval.json\"" << log_files << "},\n"
           << "  \"source_run\": " << json_string(run) << ",\n  \"source_checkpoint\": "
           << json_string(checkpoint_path.string()) << ",\n  \"invocations\": ";
  manifest << invocations_json(run);
  manifest << ",\n  \"exported_by\": {\"commit\": " << json_string(exporting_commit)
           << ", \"command\": " << json_string(call.command_line()) << "},\n"
           << "  \"seed\": " << config.seed
           << ",\n  \"iterations\": " << static_cast<long long>(iteration) << ",\n"
           << "  \"env_steps\": " << static_cast<long long>(totals.env_steps)
           << ",\n  \"wall_s\": " << totals.wall_s << ",\n"
           << "  \"gain_scale\": " << request.options.engine.config.gain_scale << ",\n"
           << "  \"config\": " << json_string(rl::to_string(config)) << ",\n"
           << "  \"split\": " << split_json(request.options.held_out, held_out, *motions) << ",\n"
           << "  \"eval\": " << eval_json << ",\n"
           << "  \"eval_strict\": " << tracking_json(strict, strict_rows) << ",\n"
           << "  \"regression\": " << regression_json(evaluation, rows) << "\n}\n";
  std::ofstream(out_dir / "manifest.json") << manifest.str();
  print_tracking_table(stdout, evaluation, rows);
  print_tracking_table(stdout, strict, strict_rows);
  std::printf("exported %s (iteration %lld, %.0f env-steps, %.0f s of training) to %s\n", run.c_str(),
              static_cast<long long>(iteration), totals.env_steps, totals.wall_s, out.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  cli::add_string(app, "run", o->run, "the train teacher run", "DIR");
  cli::default_text(
      cli::add_string(app, "checkpoint", o->checkpoint, "the checkpoint exported", "FILE"),
      "DIR/checkpoint.ckpt");
  cli::add_string(app, "out", o->out, "the model directory written", "DIR");
  add_teacher_options(app, o->request.options, 0);
  return [o](const cli::Invocation& call) { return export_teacher(*o, call); };
}

const cli::Registrar registrar(
    {"export teacher",
     "write a teacher run's policy, config, evaluation and manifest to a model directory", setup});

}  // namespace
}  // namespace mpyr::apps
