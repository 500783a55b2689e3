// `mpyr export task`: turns a downstream task run into a shippable model directory — policy.ckpt
// (the actor, its selector for Mixture of Interfaces, observation statistics and log-std only),
// task.txt, config.txt, eval.json (the exported policy on the run's fixed evaluation episodes),
// the run's logs, and manifest.json (run commands and commits, seed, iterations, env-steps, wall
// time, the evaluation, and the regression bar the CI test of the committed policy uses).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/cli.hpp"
#include "apps/json_text.hpp"
#include "apps/provenance.hpp"
#include "apps/task_setup.hpp"
#include "apps/training_run.hpp"
#include "nn/checkpoint.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

// The CI bar of an exported policy: this share of its measured return. A policy that lost its
// skill falls far below it (speed: about 100 for standing still against 240 trained), while
// another CPU's float rounding or a small engine change moves the return by a few percent.
constexpr double kRegressionShare = 0.85;

struct ExportOptions {
  std::string run, out, checkpoint;
  TeacherOptions options;
};

int export_task(ExportOptions& o, const cli::Invocation& call) {
  finish_teacher_options(o.options);
  if (o.run.empty() || o.out.empty()) throw cli::UsageError("export task: give --run DIR and --out DIR");
  const fs::path run_dir(o.run), out_dir(o.out);
  const std::string exporting_commit = source_commit();  // before anything is written
  const TaskChoice choice = load_task_choice((run_dir / "task.txt").string());
  const rl::PpoConfig config = rl::load_ppo_config((run_dir / "config.txt").string());
  const fs::path checkpoint_path = !o.checkpoint.empty()           ? fs::path(o.checkpoint)
                                   : fs::exists(run_dir / "best.ckpt") ? run_dir / "best.ckpt"
                                                                       : run_dir / "checkpoint.ckpt";
  const nn::Checkpoint learner = nn::Checkpoint::load(checkpoint_path);
  const RunTotals totals = load_run_totals(learner);
  const double iteration = export_policy_checkpoint(learner, o.out);
  std::ofstream(out_dir / "config.txt") << rl::to_string(config);
  std::ofstream(out_dir / "task.txt") << to_string(choice);
  const std::vector<std::string> logs = copy_run_logs(o.run, o.out, "", "export task");

  const uint64_t eval_seed = config.seed + kTaskEvaluationSeedOffset;
  const TaskPolicyEvaluation evaluation =
      evaluate_task_policy(choice, config, (out_dir / "policy.ckpt").string(), o.options, eval_seed);
  const std::string eval_json = rl::task_evaluation_json(evaluation.result);
  std::ofstream(out_dir / "eval.json") << eval_json << "\n";

  std::ostringstream manifest;
  manifest.precision(10);
  std::string log_files;
  for (const std::string& name : logs)
    log_files += ", " + json_string(name.substr(0, name.find('.'))) + ": " + json_string(name);
  manifest << "{\n  \"model\": " << json_string("downstream task policy: " + choice.task + " through " + choice.interface)
           << ",\n  \"files\": {\"policy\": \"policy.ckpt\", \"task\": \"task.txt\", \"config\": \"config.txt\", "
           << "\"eval\": \"eval.json\"" << log_files << "},\n"
           << "  \"task\": " << json_string(choice.task) << ",\n  \"interface\": " << json_string(choice.interface)
           << ",\n  \"pyramid\": " << json_string(choice.pyramid) << ",\n"
           << "  \"source_run\": " << json_string(o.run) << ",\n  \"source_checkpoint\": "
           << json_string(checkpoint_path.string()) << ",\n  \"invocations\": " << invocations_json(o.run)
           << ",\n  \"exported_by\": {\"commit\": " << json_string(exporting_commit)
           << ", \"command\": " << json_string(call.command_line()) << ", \"machine\": " << json_string(machine_name())
           << "},\n  \"seed\": " << config.seed << ",\n  \"iterations\": " << static_cast<long long>(iteration)
           << ",\n  \"env_steps\": " << static_cast<long long>(totals.env_steps) << ",\n  \"wall_s\": " << totals.wall_s
           << ",\n  \"eval_seed\": " << eval_seed << ",\n  \"eval\": " << eval_json
           << ",\n  \"regression\": {\"min_return\": " << kRegressionShare * evaluation.result.mean_return
           << ", \"rule\": " << json_string("0.85 x the exported evaluation's mean return") << "}\n}\n";
  std::ofstream(out_dir / "manifest.json") << manifest.str();
  std::printf("exported %s (%s through %s, iteration %lld, %.0f env-steps, %.0f s of training) to %s: mean return %.2f "
              "over %d episodes\n",
              o.run.c_str(), choice.task.c_str(), choice.interface.c_str(), static_cast<long long>(iteration),
              totals.env_steps, totals.wall_s, o.out.c_str(), evaluation.result.mean_return,
              evaluation.result.episodes);
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  cli::add_string(app, "run", o->run, "the train task run", "DIR");
  cli::default_text(cli::add_string(app, "checkpoint", o->checkpoint, "the checkpoint exported", "FILE"),
                    "DIR/best.ckpt, else DIR/checkpoint.ckpt");
  cli::add_string(app, "out", o->out, "the model directory written", "DIR");
  add_teacher_options(app, o->options, 64);
  return [o](const cli::Invocation& call) { return export_task(*o, call); };
}

const cli::Registrar registrar(
    {"export task", "write a downstream task run's policy, task, config, evaluation and manifest to a model directory",
     setup});

}  // namespace
}  // namespace mpyr::apps
