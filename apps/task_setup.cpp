// Tasks and interfaces by name, and the run's task.txt.
#include "apps/task_setup.hpp"

#include <filesystem>
#include <initializer_list>
#include <stdexcept>

#include "apps/pyramid_setup.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/model_compose.hpp"
#include "engine/trajectory.hpp"
#include "pyramid/latent_interface.hpp"
#include "pyramid/mixture_interface.hpp"
#include "pyramid/residual_interface.hpp"
#include "rl/config_text.hpp"
#include "rl/reach_task.hpp"
#include "rl/speed_task.hpp"
#include "rl/strike_task.hpp"

namespace mpyr::apps {

void add_task_choice(CLI::App& app, TaskChoice& choice) {
  choice.pyramid = default_pyramid_path();
  cli::add_choice(app, "task", choice.task, {"speed", "reach", "strike"}, "the downstream task");
  cli::add_choice(app, "interface", choice.interface, {"raw", "z1", "z2", "z3", "residual", "moi"},
                  "the action interface: raw PD targets, a pyramid level's latent, the Residual "
                  "Interfaces or the Mixture of Interfaces");
  cli::add_string(app, "pyramid", choice.pyramid, "the frozen pyramid of the latent interfaces",
                  "DIR");
}

void finish_task_choice(TaskChoice& choice) {
  if (choice.interface == "raw") choice.pyramid.clear();
}

std::string to_string(const TaskChoice& choice) {
  namespace ct = rl::config_text;
  std::string text = "task = ";
  text += ct::quoted(choice.task) + "\ninterface = " + ct::quoted(choice.interface) + "\n";
  if (!choice.pyramid.empty()) text += "pyramid = " + ct::quoted(choice.pyramid) + "\n";
  return text;
}

TaskChoice load_task_choice(const std::string& path) {
  namespace ct = rl::config_text;
  const auto one_of = [](const ct::Value& v, std::initializer_list<const char*> names) {
    const std::string& value = ct::parse_string(v);
    std::string known;
    for (const char* name : names) {
      if (value == name) return value;
      known += (known.empty() ? "" : ", ") + std::string(name);
    }
    throw std::invalid_argument("expected one of " + known + ", got \"" + value + "\"");
  };
  ct::Setters<TaskChoice> setters;
  setters["task"] = [&](TaskChoice& c, const ct::Value& v) {
    c.task = one_of(v, {"speed", "reach", "strike"});
  };
  setters["interface"] = [&](TaskChoice& c, const ct::Value& v) {
    c.interface = one_of(v, {"raw", "z1", "z2", "z3", "residual", "moi"});
  };
  setters["pyramid"] = [](TaskChoice& c, const ct::Value& v) { c.pyramid = ct::parse_string(v); };
  return ct::parse<std::runtime_error>(ct::read_file<std::runtime_error>(path), path, setters,
                                       TaskChoice{});
}

std::shared_ptr<rl::DownstreamTask> make_downstream_task(
    const std::string& name, const engine::Model& model, const engine::StepConfig& physics,
    std::shared_ptr<const humanoid::MotionLibrary> motions, uint64_t seed, uint64_t first_env) {
  rl::DownstreamTaskConfig config;
  config.seed = seed;
  config.first_env = first_env;
  if (name == "speed")
    return std::make_shared<rl::SpeedTask>(model, physics, std::move(motions), config);
  if (name == "reach")
    return std::make_shared<rl::ReachTask>(model, physics, std::move(motions), config);
  if (name == "strike")
    return std::make_shared<rl::StrikeTask>(model, physics, std::move(motions), config);
  throw std::invalid_argument("unknown task '" + name + "' (speed, reach or strike)");
}

std::string default_strike_target_path() {
  return (std::filesystem::path(default_model_path()).parent_path() / "strike_target.xml").string();
}

engine::Model load_task_model(const EngineOptions& options, const TaskChoice& choice) {
  engine::Model humanoid = load_model(options);
  if (choice.task != "strike") return humanoid;
  return engine::compose(humanoid, engine::load_mjcf(default_strike_target_path()));
}

std::unique_ptr<pyramid::PyramidModel> load_task_pyramid(const TaskChoice& choice) {
  if (choice.level() == 0) return nullptr;
  auto model = std::make_unique<pyramid::PyramidModel>(
      pyramid::PyramidModel::load(pyramid_checkpoint_path(choice.pyramid)));
  if (model->num_levels() < choice.level())
    throw std::runtime_error(choice.pyramid + ": the pyramid has " +
                             std::to_string(model->num_levels()) + " level(s); interface " +
                             choice.interface + " needs level " + std::to_string(choice.level()));
  return model;
}

std::shared_ptr<rl::ActionInterface> make_action_interface(const TaskChoice& choice,
                                                           pyramid::PyramidModel* pyramid,
                                                           const engine::Model& model, int envs,
                                                           int obs_dim) {
  if (choice.level() == 0) return nullptr;
  if (choice.interface == "moi")
    return std::make_shared<pyramid::MixtureInterface>(*pyramid, envs, obs_dim,
                                                       rl::PdActionMap::from_model(model));
  if (choice.interface == "residual")
    return std::make_shared<pyramid::ResidualInterface>(*pyramid, choice.level(), envs, obs_dim,
                                                        rl::PdActionMap::from_model(model));
  return std::make_shared<pyramid::LatentInterface>(*pyramid, choice.level(), envs, obs_dim,
                                                    rl::PdActionMap::from_model(model));
}

rl::HumanoidEnvConfig task_env_config(const TeacherOptions& options, const TaskChoice& choice,
                                      int envs) {
  rl::HumanoidEnvConfig config = tracking_env_config(options, envs);
  if (choice.interface == "raw") config.action_scale = kRawTaskActionScale;
  return config;
}

TaskPolicyEvaluation evaluate_task_policy(const TaskChoice& choice, const rl::PpoConfig& config,
                                          const std::string& checkpoint, const TeacherOptions& options,
                                          uint64_t eval_seed, const std::optional<std::string>& record,
                                          int record_envs) {
  rl::GaussianPolicy policy = rl::GaussianPolicy::load(nn::Checkpoint::load(checkpoint));
  policy.set_matmul_precision(config.matmul_precision);
  const engine::Model model = load_task_model(options.engine, choice);
  auto motions = load_motions(options.motions, load_model(options.engine));
  auto task = make_downstream_task(choice.task, model, options.engine.config, motions, eval_seed);
  const std::unique_ptr<pyramid::PyramidModel> pyramid = load_task_pyramid(choice);
  rl::HumanoidEnv env(model, task_env_config(options, choice, options.envs), task,
                      make_action_interface(choice, pyramid.get(), model, options.envs, task->obs_dim()));
  if (policy.obs_dim() != env.obs_dim() || policy.action_dim() != env.action_dim())
    throw std::runtime_error(checkpoint + ": a policy of " + std::to_string(policy.obs_dim()) + " -> " +
                             std::to_string(policy.action_dim()) + " for an env of " +
                             std::to_string(env.obs_dim()) + " -> " + std::to_string(env.action_dim()));
  std::unique_ptr<engine::TrajectoryRecorder> recorder;
  if (record) {
    recorder = std::make_unique<engine::TrajectoryRecorder>(
        env.simulator().model(), std::min(record_envs, options.envs),
        env.simulator().config().timestep * env.config().substeps);
    recorder->set_label(choice.task + " through " + choice.interface + ": " + checkpoint);
    env.set_recorder(recorder.get());
  }
  TaskPolicyEvaluation out;
  out.result = rl::evaluate_task(env, policy, eval_seed);
  out.max_episode_steps = env.config().max_episode_steps;
  if (recorder) {
    env.set_recorder(nullptr);
    recorder->write(*record);
  }
  return out;
}

}  // namespace mpyr::apps
