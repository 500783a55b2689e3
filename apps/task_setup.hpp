// What the downstream task commands share (`train task`, `eval task`): the task by name, the
// interface by name, the task env's settings, and the run's task.txt that records both.
#pragma once

#include <memory>
#include <string>

#include "apps/teacher_setup.hpp"
#include "rl/downstream_task.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::apps {

// The paper's raw-action baseline scales PHC's PD action ranges by 0.3 (appendix table).
inline constexpr double kRawTaskActionScale = 0.3;

struct TaskChoice {
  std::string task = "speed";     // speed | reach
  std::string interface = "raw";  // raw (z1, z2, z3 come with the pyramid interfaces)
};

// --task and --interface, checked against the tasks and interfaces that exist.
TaskChoice parse_task_choice(cli::Args& args);
// "task = speed\ninterface = raw\n", and back (errors name the file and line).
std::string to_string(const TaskChoice& choice);
TaskChoice load_task_choice(const std::string& path);

std::shared_ptr<rl::DownstreamTask> make_downstream_task(
    const std::string& name, const engine::Model& model, const engine::StepConfig& physics,
    std::shared_ptr<const humanoid::MotionLibrary> motions, uint64_t seed);

// The tracking env's settings (gains, substeps, 300-step episodes) for `envs` envs, with the
// interface's action scale.
rl::HumanoidEnvConfig task_env_config(const TeacherOptions& options, const TaskChoice& choice,
                                      int envs);

}  // namespace mpyr::apps
