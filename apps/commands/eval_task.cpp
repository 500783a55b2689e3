// `mpyr eval task`: a downstream task run's policy (its best checkpoint by default) on fixed
// evaluation episodes, deterministic mean actions through the run's interface
// (rl/task_evaluator.hpp); a table or --json, and optionally a trajectory for the viewer.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/cli.hpp"
#include "apps/task_setup.hpp"
#include "engine/trajectory.hpp"
#include "rl/ppo_config.hpp"
#include "rl/task_evaluator.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

int eval_task(cli::Args& args) {
  const std::string run = args.get_string("run", "");
  const std::string chosen = args.get_string("checkpoint", "");
  const bool json = args.flag("json");
  const auto record = args.get_optional("record");
  const int record_envs = static_cast<int>(args.get_int("record-envs", 4, 1, 64));
  const auto seed = args.get_optional("eval-seed");
  TeacherOptions options = parse_teacher_options(args, 64);
  args.finish();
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
  options.engine = task_engine_options(options.engine, model);
  auto motions = load_motions(options.motions, load_model(options.engine));
  const uint64_t eval_seed = seed ? std::stoull(*seed) : config.seed + kTaskEvaluationSeedOffset;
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

const cli::Registrar registrar(
    {"eval task",
     "--run DIR [--checkpoint FILE (default DIR/best.ckpt, else DIR/checkpoint.ckpt)] [--envs N "
     "(64)] "
     "[--eval-seed K (the run's evaluation seed)] [--json] [--record FILE.traj [--record-envs E]] "
     "[--threads T]",
     "a downstream task policy on fixed evaluation episodes (return, reward per step, falls)",
     eval_task});

}  // namespace
}  // namespace mpyr::apps
