// Tasks and interfaces by name, and the run's task.txt.
#include "apps/task_setup.hpp"

#include <initializer_list>
#include <stdexcept>

#include "rl/config_text.hpp"
#include "rl/reach_task.hpp"
#include "rl/speed_task.hpp"

namespace mpyr::apps {

TaskChoice parse_task_choice(cli::Args& args) {
  TaskChoice choice;
  choice.task = args.get_choice("task", choice.task, {"speed", "reach"});
  choice.interface = args.get_choice("interface", choice.interface, {"raw"});
  return choice;
}

std::string to_string(const TaskChoice& choice) {
  return "task = " + choice.task + "\ninterface = " + choice.interface + "\n";
}

TaskChoice load_task_choice(const std::string& path) {
  namespace ct = rl::config_text;
  const auto one_of = [](const std::string& value, std::initializer_list<const char*> names) {
    std::string known;
    for (const char* name : names) {
      if (value == name) return value;
      known += (known.empty() ? "" : ", ") + std::string(name);
    }
    throw std::invalid_argument("expected one of " + known + ", got \"" + value + "\"");
  };
  const ct::Setters<TaskChoice> setters = {{"task",
                                            [&](TaskChoice& c, const std::string& v) {
                                              c.task = one_of(v, {"speed", "reach"});
                                            }},
                                           {"interface", [&](TaskChoice& c, const std::string& v) {
                                              c.interface = one_of(v, {"raw"});
                                            }}};
  return ct::parse<std::runtime_error>(ct::read_file<std::runtime_error>(path), path, setters,
                                       TaskChoice{});
}

std::shared_ptr<rl::DownstreamTask> make_downstream_task(
    const std::string& name, const engine::Model& model, const engine::StepConfig& physics,
    std::shared_ptr<const humanoid::MotionLibrary> motions, uint64_t seed) {
  rl::DownstreamTaskConfig config;
  config.seed = seed;
  if (name == "speed")
    return std::make_shared<rl::SpeedTask>(model, physics, std::move(motions), config);
  if (name == "reach")
    return std::make_shared<rl::ReachTask>(model, physics, std::move(motions), config);
  throw std::invalid_argument("unknown task '" + name + "' (speed or reach)");
}

rl::HumanoidEnvConfig task_env_config(const TeacherOptions& options, const TaskChoice& choice,
                                      int envs) {
  rl::HumanoidEnvConfig config = tracking_env_config(options, envs);
  if (choice.interface == "raw") config.action_scale = kRawTaskActionScale;
  return config;
}

}  // namespace mpyr::apps
