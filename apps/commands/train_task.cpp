// `mpyr train task`: PPO on a downstream task (speed, reach, strike) through an action interface:
// raw PD targets, or a residual around the prior mean of a frozen pyramid level (z1, z2, z3; one
// decision every 1, 5, 10 control steps, SMDP transitions in PPO's storage). The run directory,
// JSONL log, checkpoints and bit-exact --resume are those of apps/training_run.hpp; <run>/task.txt
// records the task and interface, and every --eval-every iterations the deterministic policy is
// scored on
// --eval-envs fixed episodes (rl/task_evaluator.hpp) into <run>/eval.jsonl, the best into
// best.ckpt.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/parallel.hpp"
#include "apps/task_setup.hpp"
#include "apps/training_run.hpp"
#include "rl/env_shard.hpp"
#include "rl/task_evaluator.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

// The downstream defaults of the paper's appendix, with the compact networks of our CPU budget
// (docs/downstream.md, "Departures").
rl::PpoConfig downstream_defaults(const TaskChoice& choice) {
  rl::PpoConfig config;
  config.minibatch_size = 1024;
  config.actor_hidden = {512, 256};
  config.critic_hidden = {512, 256};
  config.log_std = choice.interface == "raw" ? -2.9 : -1.0;
  config.actor_lr = nn::Schedule::constant(choice.interface == "raw" ? 1e-5 : 2e-5);
  config.critic_lr = nn::Schedule::constant(2e-5);
  // Mixture of Interfaces: a selector over the pyramid's three levels (the paper's MoI settings;
  // the budget cost stays off unless a config sets option_cost).
  if (choice.interface == "moi") config.selector_choices = choice.level();
  return config;
}

TaskChoice run_task_choice(const TrainingRunOptions& run, const TaskChoice& requested, bool given) {
  const fs::path path = fs::path(run.directory) / "task.txt";
  if (!run.resume) {
    if (world_root()) {  // rank 0 alone writes into the run directory
      fs::create_directories(run.directory);
      std::ofstream(path) << to_string(requested);
    }
    return requested;
  }
  const TaskChoice stored = load_task_choice(path.string());
  if (given && (stored.task != requested.task || stored.interface != requested.interface))
    throw cli::UsageError("train task: " + run.directory + " trains " + stored.task + " through " +
                          stored.interface +
                          "; resume it without --task/--interface or with those");
  return stored;
}

struct TaskRunOptions {
  TrainingRunOptions run;
  std::optional<std::string> config;
  TaskChoice choice;
  int eval_envs = 64;
  TeacherOptions teacher;
};

int train_task(TaskRunOptions& o, const cli::Invocation& call) {
  TrainingRunOptions& run = o.run;
  nn::Communicator& ranks = world();
  run.communicator = &ranks;
  const auto& config_file = o.config;
  const bool choice_given = call.given("task") || call.given("interface");
  TaskChoice& requested = o.choice;
  finish_task_choice(requested);
  const int eval_envs = o.eval_envs;
  TeacherOptions& options = o.teacher;
  finish_run_env_options(call, run, options);
  if (run.directory.empty())
    throw cli::UsageError("train task: give --out DIR (new run) or --resume DIR");

  rl::PpoConfig config = downstream_defaults(requested);
  config.seed = options.engine.seed;
  if (config_file) config = rl::load_ppo_config(*config_file, config);
  run.command_line = call.command_line();
  if (run.resume && !fs::exists(fs::path(run.directory) / "task.txt"))
    throw std::runtime_error(run.directory + ": not a task run to resume (no task.txt)");
  config = prepare_run_directory(run, config);
  const TaskChoice choice = run_task_choice(run, requested, choice_given);
  if ((config.selector_choices > 0) != (choice.interface == "moi"))
    throw cli::UsageError("train task: selector_choices = " + std::to_string(config.selector_choices) +
                          " with interface " + choice.interface +
                          "; only the moi interface has a selector (over its pyramid's levels)");

  const engine::Model model = load_task_model(options.engine, choice);
  auto motions = load_motions(options.motions, load_model(options.engine));
  const std::unique_ptr<pyramid::PyramidModel> pyramid = load_task_pyramid(choice);
  const rl::EnvShard shard = rl::env_shard(options.envs, ranks.rank(), ranks.size());
  auto task = make_downstream_task(choice.task, model, options.engine.config, motions, config.seed,
                                   static_cast<uint64_t>(shard.first));
  rl::HumanoidEnv env(
      model, task_env_config(options, choice, shard.count), task,
      make_action_interface(choice, pyramid.get(), model, shard.count, task->obs_dim()));
  rl::Ppo ppo(env.obs_dim(), env.action_dim(), shard.count, config, ranks);
  auto eval_task = make_downstream_task(choice.task, model, options.engine.config, motions,
                                        config.seed + kTaskEvaluationSeedOffset);
  rl::HumanoidEnv eval_env(
      model, task_env_config(options, choice, eval_envs), eval_task,
      make_action_interface(choice, pyramid.get(), model, eval_envs, eval_task->obs_dim()));
  run.evaluate = [&](const nn::Checkpoint& policy_file) {
    rl::GaussianPolicy policy = rl::GaussianPolicy::load(policy_file);
    policy.set_matmul_precision(config.matmul_precision);
    const rl::TaskEvaluation evaluation =
        rl::evaluate_task(eval_env, policy, config.seed + kTaskEvaluationSeedOffset);
    TrainingRunOptions::Evaluation result;
    result.json_members = "\"task\": " + rl::task_evaluation_json(evaluation);
    result.score = evaluation.mean_return;
    return result;
  };
  print_ranks("train task", ranks, options.envs);
  if (ranks.is_root())
    std::fprintf(stderr, "train task: %s through %s, %d envs, obs %d, actions %d, %d threads\n",
                 choice.task.c_str(), choice.interface.c_str(), options.envs, env.obs_dim(),
                 env.action_dim(), options.engine.threads);
  run_training(env, ppo, run);
  if (ranks.is_root())
    std::printf("run %s: %lld iterations; log %s/log.jsonl; checkpoint %s/checkpoint.ckpt\n",
              run.directory.c_str(), static_cast<long long>(ppo.iterations()),
              run.directory.c_str(), run.directory.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<TaskRunOptions>();
  TrainingRunOptions& run = o->run;
  add_run_options(app, run, "train task", 500);
  add_task_choice(app, o->choice);
  cli::add_optional(app, "config", o->config, "PPO settings (TOML, docs/configs.md)", "FILE.toml");
  run.evaluate_every = 25;
  cli::add_int(app, "eval-every", run.evaluate_every, 0, 100000000,
               "iterations between evaluations (0: none)");
  cli::add_int(app, "eval-envs", o->eval_envs, 1, 65536, "fixed evaluation episodes, one env each");
  cli::add_string(app, "record", run.record_path,
                  "record the first envs of the last iteration's rollout (a trajectory)",
                  "FILE.traj");
  cli::add_int(app, "record-envs", run.record_envs, 1, 64, "envs recorded");
  add_teacher_options(app, o->teacher, 512);
  return [o](const cli::Invocation& call) { return train_task(*o, call); };
}

const cli::Registrar registrar(
    {"train task",
     "train a downstream task policy with PPO through an action interface (resumable run "
     "directory)",
     setup});

}  // namespace
}  // namespace mpyr::apps
