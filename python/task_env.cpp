// Task envs from the commands' options, through the commands' setup functions.
#include "python/task_env.hpp"

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::python {
namespace {

constexpr int kDefaultEnvs = 16;

}  // namespace

TaskEnv::TaskEnv(const std::string& task, const std::vector<std::string>& options) {
  if (task != "tracking" && task != "speed" && task != "reach" && task != "strike")
    throw cli::UsageError("VectorEnv: task expects one of tracking|speed|reach|strike, got '" +
                          task + "'");
  std::vector<std::string> words = options;
  if (task != "tracking") words.insert(words.end(), {"--task", task});
  cli::parse_words("VectorEnv", words, [&](CLI::App& app) {
    apps::add_task_choice(app, choice_);
    apps::add_teacher_options(app, options_, kDefaultEnvs);
  });
  apps::finish_task_choice(choice_);
  // tracking takes the interface and pyramid options of a downstream task, not its --task
  if (task == "tracking") choice_.task = task;
  apps::finish_teacher_options(options_);

  const int envs = options_.envs;
  pyramid_ = apps::load_task_pyramid(choice_);
  if (task == "tracking") {  // as `mpyr train teacher`
    const engine::Model model = apps::load_model(options_.engine);
    auto motions = apps::load_motions(options_.motions, model);
    rl::TrackingTaskConfig config;
    config.seed = options_.engine.seed;
    config.held_out_clips = apps::held_out_clips(options_, *motions);
    auto tracking = std::make_shared<rl::TrackingTask>(model, motions, config);
    env_ = std::make_unique<rl::HumanoidEnv>(
        model, apps::tracking_env_config(options_, envs), tracking,
        apps::make_action_interface(choice_, pyramid_.get(), model, envs, tracking->obs_dim()));
    return;
  }
  // as `mpyr train task`
  const engine::Model model = apps::load_task_model(options_.engine, choice_);
  auto motions = apps::load_motions(options_.motions, apps::load_model(options_.engine));
  auto downstream = apps::make_downstream_task(choice_.task, model, options_.engine.config, motions,
                                               options_.engine.seed);
  env_ = std::make_unique<rl::HumanoidEnv>(
      model, apps::task_env_config(options_, choice_, envs), downstream,
      apps::make_action_interface(choice_, pyramid_.get(), model, envs, downstream->obs_dim()));
}

int TaskEnv::decision_horizon() const {
  if (choice_.interface == "moi") return 0;
  if (choice_.interface == "raw" || choice_.interface == "residual") return 1;
  return pyramid_->level(choice_.level()).spec().horizon;
}

rl::VecEnvStep TaskEnv::reset(uint64_t seed) {
  apps::set_thread_count(options_.engine.threads);
  return env_->reset(seed);
}

rl::VecEnvStep TaskEnv::step(const float* actions) {
  apps::set_thread_count(options_.engine.threads);
  return env_->step(actions);
}

}  // namespace mpyr::python
