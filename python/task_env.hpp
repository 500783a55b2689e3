// A task env of the Python module, set up as the commands set theirs up: "tracking" as `mpyr train
// teacher` does (the motion-tracking task, held-out clips never drawn, the teacher's PD mapping),
// "speed" | "reach" | "strike" as `mpyr train task` does (the task's scene and contact slots, the
// raw interface's 0.3 action scale), through any interface of apps::TaskChoice (raw, z1, z2, z3,
// residual, moi) over a frozen pyramid. The options are the commands' own (--envs, --threads,
// --seed, --motions, --pyramid, --interface, --episode-steps, --gain-scale, --held-out, --dt, ...),
// parsed by the same functions, so defaults and checks are theirs (cli::UsageError names the
// option). The task's draws and the default reset seed are --seed, as in `train task`.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "apps/task_setup.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::python {

class TaskEnv {
 public:
  // task: tracking | speed | reach | strike; options: the command-line words of the options.
  TaskEnv(const std::string& task, const std::vector<std::string>& options);

  const std::string& task() const { return choice_.task; }
  const std::string& interface() const { return choice_.interface; }
  // The pyramid directory of a latent interface (empty for raw).
  const std::string& pyramid_path() const { return choice_.pyramid; }
  int threads() const { return options_.engine.threads; }
  uint64_t seed() const { return options_.engine.seed; }
  // Control steps one decision covers: 1 for raw and residual, H_l for zl, 0 for moi (the
  // chosen level's: see the decision mask).
  int decision_horizon() const;

  // reset() and step() of the env, at this env's thread count (apps::set_thread_count).
  rl::VecEnvStep reset(uint64_t seed);
  rl::VecEnvStep step(const float* actions);
  const rl::HumanoidEnv& env() const { return *env_; }
  void clear_episode_stats() { env_->clear_episode_stats(); }

 private:
  apps::TaskChoice choice_;
  apps::TeacherOptions options_;
  std::unique_ptr<pyramid::PyramidModel> pyramid_;  // outlives env_ (its interface refers to it)
  std::unique_ptr<rl::HumanoidEnv> env_;
};

}  // namespace mpyr::python
