// What the downstream task commands share (`train task`, `eval task`): the task by name, the
// interface by name, the task env's settings, and the run's task.txt that records both.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "apps/teacher_setup.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/downstream_task.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/ppo_config.hpp"
#include "rl/task_evaluator.hpp"

namespace mpyr::apps {

// The paper's raw-action baseline scales PHC's PD action ranges by 0.3 (appendix table).
inline constexpr double kRawTaskActionScale = 0.3;

// Evaluation episodes draw from the run's seed plus this, apart from the training episodes'.
inline constexpr uint64_t kTaskEvaluationSeedOffset = 1'000'003;

struct TaskChoice {
  std::string task = "speed";     // speed | reach | strike
  std::string interface = "raw";  // raw | z1 | z2 | z3 | residual | moi
  std::string pyramid;            // the frozen pyramid of z1..z3 (an exported model directory)
  // The pyramid level the policy acts in: 0 for raw, 1..3 for zL, and for the residual cascade
  // the level it starts from (3: dz3, dz2, dz1); Mixture of Interfaces chooses among levels 1..3.
  int level() const {
    return interface == "raw" ? 0 : interface == "residual" || interface == "moi" ? 3 : interface[1] - '0';
  }
};

// Declares --task, --interface and --pyramid (default: the committed pyramid) on `app`, bound to
// `choice`; the tasks and interfaces are those that exist.
void add_task_choice(CLI::App& app, TaskChoice& choice);
// After the parse: the raw interface has no pyramid.
void finish_task_choice(TaskChoice& choice);
// "task = speed\ninterface = z2\npyramid = DIR\n", and back (errors name the file and line).
std::string to_string(const TaskChoice& choice);
TaskChoice load_task_choice(const std::string& path);

// The bundled strike target (assets/strike_target.xml, beside the bundled humanoid).
std::string default_strike_target_path();
// The scene a task runs in: the humanoid of --model, composed with the strike target for strike.
engine::Model load_task_model(const EngineOptions& options, const TaskChoice& choice);

// first_env: the run-wide index of the task's env 0 (a rank's first env in a data-parallel run).
std::shared_ptr<rl::DownstreamTask> make_downstream_task(
    const std::string& name, const engine::Model& model, const engine::StepConfig& physics,
    std::shared_ptr<const humanoid::MotionLibrary> motions, uint64_t seed, uint64_t first_env = 0);

// The interface of a choice: null for raw (the env's own RawPdInterface with the action scale of
// task_env_config), else the pyramid level's LatentInterface over `pyramid` (which must outlive
// it).
std::shared_ptr<rl::ActionInterface> make_action_interface(const TaskChoice& choice,
                                                           pyramid::PyramidModel* pyramid,
                                                           const engine::Model& model, int envs,
                                                           int obs_dim);
// The frozen pyramid of a latent choice, checked to hold its level (null for raw).
std::unique_ptr<pyramid::PyramidModel> load_task_pyramid(const TaskChoice& choice);

// The tracking env's settings (gains, substeps, 300-step episodes) for `envs` envs, with the
// interface's action scale.
rl::HumanoidEnvConfig task_env_config(const TeacherOptions& options, const TaskChoice& choice,
                                      int envs);

// A task policy on the fixed evaluation episodes of eval_seed, deterministic mean actions through
// the choice's interface (what `mpyr eval task` and `mpyr export task` report). With `record`,
// the first record_envs envs are written there as a trajectory.
struct TaskPolicyEvaluation {
  rl::TaskEvaluation result;
  int max_episode_steps = 0;
};
TaskPolicyEvaluation evaluate_task_policy(const TaskChoice& choice, const rl::PpoConfig& config,
                                          const std::string& checkpoint, const TeacherOptions& options,
                                          uint64_t eval_seed, const std::optional<std::string>& record = {},
                                          int record_envs = 4);

}  // namespace mpyr::apps
