// `mpyr eval task`: a downstream task run's policy (its best checkpoint by default) on fixed
// evaluation episodes, deterministic mean actions through the run's interface
// (rl/task_evaluator.hpp); a table or --json, and optionally a trajectory for the viewer.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/task_setup.hpp"
#include "engine/trajectory.hpp"
#include "rl/ppo_config.hpp"
#include "rl/task_evaluator.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

struct EvalOptions {
  std::string run, checkpoint;
  bool json = false;
  std::optional<std::string> record;
  int record_envs = 4;
  uint64_t eval_seed = 0;
  TeacherOptions teacher;
};

int eval_task(const EvalOptions& o, const cli::Invocation& call) {
  const std::string& run = o.run;
  const std::string& chosen = o.checkpoint;
  const bool json = o.json;
  const auto& record = o.record;
  const int record_envs = o.record_envs;
  TeacherOptions options = o.teacher;
  finish_teacher_options(options);
  if (run.empty()) throw cli::UsageError("eval task: give --run DIR (a train task run)");
  const fs::path dir(run);
  const TaskChoice choice = load_task_choice((dir / "task.txt").string());
  const rl::PpoConfig config = rl::load_ppo_config((dir / "config.txt").string());
  const fs::path checkpoint = !chosen.empty()                 ? fs::path(chosen)
                              : fs::exists(dir / "best.ckpt") ? dir / "best.ckpt"
                                                              : dir / "checkpoint.ckpt";
  rl::GaussianPolicy policy = rl::GaussianPolicy::load(nn::Checkpoint::load(checkpoint));
  policy.set_matmul_precision(config.matmul_precision);

  const engine::Model model = load_task_model(options.engine, choice);
  auto motions = load_motions(options.motions, load_model(options.engine));
  const uint64_t eval_seed =
      call.given("eval-seed") ? o.eval_seed : config.seed + kTaskEvaluationSeedOffset;
  auto task = make_downstream_task(choice.task, model, options.engine.config, motions, eval_seed);
  const std::unique_ptr<pyramid::PyramidModel> pyramid = load_task_pyramid(choice);
  rl::HumanoidEnv env(
      model, task_env_config(options, choice, options.envs), task,
      make_action_interface(choice, pyramid.get(), model, options.envs, task->obs_dim()));
  if (policy.obs_dim() != env.obs_dim() || policy.action_dim() != env.action_dim())
    throw std::runtime_error(
        checkpoint.string() + ": a policy of " + std::to_string(policy.obs_dim()) + " -> " +
        std::to_string(policy.action_dim()) + " for an env of " + std::to_string(env.obs_dim()) +
        " -> " + std::to_string(env.action_dim()));
  std::unique_ptr<engine::TrajectoryRecorder> recorder;
  if (record) {
    recorder = std::make_unique<engine::TrajectoryRecorder>(
        env.simulator().model(), std::min(record_envs, options.envs),
        env.simulator().config().timestep * env.config().substeps);
    recorder->set_label(choice.task + " through " + choice.interface + ": " + checkpoint.string());
    env.set_recorder(recorder.get());
  }
  const rl::TaskEvaluation result = rl::evaluate_task(env, policy, eval_seed);
  if (recorder) {
    env.set_recorder(nullptr);
    recorder->write(*record);
  }
  if (json) {
    std::printf("%s\n", rl::task_evaluation_json(result).c_str());
  } else {
    std::printf("%s through %s (%s), %d episodes of at most %d steps, seed %llu\n",
                choice.task.c_str(), choice.interface.c_str(), checkpoint.string().c_str(),
                result.episodes, env.config().max_episode_steps,
                static_cast<unsigned long long>(eval_seed));
    std::printf(
        "  mean return %.2f, mean reward per step %.4f, mean length %.1f, falls %d, "
        "decisions per episode %.1f\n",
        result.mean_return, result.mean_step_reward, result.mean_length, result.terminated,
        static_cast<double>(result.decisions) / std::max(1, result.episodes));
  }
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  cli::add_string(app, "run", o->run, "the train task run", "DIR");
  cli::default_text(cli::add_string(app, "checkpoint", o->checkpoint, "the policy", "FILE"),
                    "DIR/best.ckpt, else DIR/checkpoint.ckpt");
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
