// `mpyr eval task`: a downstream task run's policy (its best checkpoint by default) on fixed
// evaluation episodes, deterministic mean actions through the run's interface
// (rl/task_evaluator.hpp); a table or --json, and optionally a trajectory for the viewer.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/task_setup.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

struct EvalOptions {
  std::string run, checkpoint, pyramid;
  double min_return = 0.0;
  bool json = false;
  std::optional<std::string> record;
  int record_envs = 4;
  uint64_t eval_seed = 0;
  TeacherOptions teacher;
};

int eval_task(const EvalOptions& o, const cli::Invocation& call) {
  TeacherOptions options = o.teacher;
  finish_teacher_options(options);
  if (o.run.empty()) throw cli::UsageError("eval task: give --run DIR (a train task run or an exported task model)");
  const fs::path dir(o.run);
  TaskChoice choice = load_task_choice((dir / "task.txt").string());
  if (call.given("pyramid")) choice.pyramid = o.pyramid;
  const rl::PpoConfig config = rl::load_ppo_config((dir / "config.txt").string());
  const fs::path checkpoint = !o.checkpoint.empty()           ? fs::path(o.checkpoint)
                              : fs::exists(dir / "best.ckpt") ? dir / "best.ckpt"
                              : fs::exists(dir / "policy.ckpt") ? dir / "policy.ckpt"
                                                              : dir / "checkpoint.ckpt";
  const uint64_t eval_seed = call.given("eval-seed") ? o.eval_seed : config.seed + kTaskEvaluationSeedOffset;
  const TaskPolicyEvaluation evaluation =
      evaluate_task_policy(choice, config, checkpoint.string(), options, eval_seed, o.record, o.record_envs);
  const rl::TaskEvaluation& result = evaluation.result;
  if (o.json) {
    std::printf("%s\n", rl::task_evaluation_json(result).c_str());
  } else {
    std::printf("%s through %s (%s), %d episodes of at most %d steps, seed %llu\n", choice.task.c_str(),
                choice.interface.c_str(), checkpoint.string().c_str(), result.episodes,
                evaluation.max_episode_steps, static_cast<unsigned long long>(eval_seed));
    std::printf(
        "  mean return %.2f, mean reward per step %.4f, mean length %.1f, falls %d, "
        "decisions per episode %.1f\n",
        result.mean_return, result.mean_step_reward, result.mean_length, result.terminated,
        static_cast<double>(result.decisions) / std::max(1, result.episodes));
  }
  if (call.given("min-return") && !(result.mean_return >= o.min_return)) {
    std::fprintf(stderr, "eval task: mean return %.2f is below the required %.2f\n", result.mean_return,
                 o.min_return);
    return 1;
  }
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  cli::add_string(app, "run", o->run, "the train task run, or a model directory of `mpyr export task`", "DIR");
  cli::default_text(cli::add_string(app, "checkpoint", o->checkpoint, "the policy", "FILE"),
                    "DIR/best.ckpt, else DIR/policy.ckpt, else DIR/checkpoint.ckpt");
  cli::default_text(cli::add_string(app, "pyramid", o->pyramid, "the frozen pyramid the interface decodes through", "DIR"),
                    "the one DIR/task.txt names");
  cli::add_number(app, "min-return", o->min_return, -1e9, 1e9,
                  "exit with status 1 when the mean return is below this (regression checks)");
  cli::default_text(
      cli::add_int(app, "eval-seed", o->eval_seed, 0, 1L << 62, "seed of the evaluation episodes"),
      "the run's evaluation seed");
  cli::add_flag(app, "json", o->json, "print the result as one JSON object");
  cli::add_optional(app, "record", o->record, "record the first envs (a trajectory)", "FILE.traj");
  cli::add_int(app, "record-envs", o->record_envs, 1, 64, "envs recorded");
  add_teacher_options(app, o->teacher, 64);
  return [o](const cli::Invocation& call) { return eval_task(*o, call); };
}

const cli::Registrar registrar(
    {"eval task",
     "a downstream task policy on fixed evaluation episodes (return, reward per step, falls)",
     setup});

}  // namespace
}  // namespace mpyr::apps
