// A downstream task with its own simulator and batch state, driven without HumanoidEnv so a test
// can set the state between the task's calls (tests/rl/downstream_tasks_test.cpp,
// strike_task_test.cpp). Every env begins episode `episode` at construction.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "engine/step.hpp"
#include "humanoid/tracking.hpp"
#include "rl/downstream_task.hpp"

namespace mpyr::rl::testing_assets {

template <class Task>
struct TaskBench {
  using Make =
      std::function<std::shared_ptr<Task>(const engine::Model&, const engine::StepConfig&)>;
  engine::Model model;
  engine::StepConfig physics;
  engine::Simulator<float> sim;
  std::shared_ptr<Task> task;
  engine::BatchState<float> state;
  std::vector<float> observations, rewards;
  std::vector<uint8_t> terminated, truncated;
  std::vector<int32_t> steps;

  TaskBench(engine::Model scene, int envs, const Make& make, int64_t episode = 0)
      : model(std::move(scene)),
        physics(),
        sim(model, physics),
        task(make(model, physics)),
        state(sim.make_state(envs)),
        observations(static_cast<size_t>(envs) * task->obs_dim()),
        rewards(envs),
        terminated(envs),
        truncated(envs),
        steps(envs, 0) {
    const std::vector<uint8_t> all(envs, 1);
    const std::vector<int64_t> episodes(envs, episode);
    task->begin_episodes(all.data(), episodes.data(), state);
  }
  void observe() { task->observe(state, steps.data(), nullptr, observations.data()); }
  void score() {
    std::fill(terminated.begin(), terminated.end(), 0);
    std::fill(truncated.begin(), truncated.end(), 0);
    task->score(state, steps.data(), rewards.data(), terminated.data(), truncated.data());
  }
  const float* goal_observation(int env) const {
    return observations.data() + static_cast<size_t>(env) * task->obs_dim() +
           humanoid::kProprioceptionSize;
  }
  // Root yaw `yaw` (upright), at rest; the free joint's qpos 3..6 is (w, x, y, z).
  void set_root_yaw(int env, double yaw) {
    state.q(3, env) = static_cast<float>(std::cos(yaw / 2));
    state.q(4, env) = 0.0f;
    state.q(5, env) = 0.0f;
    state.q(6, env) = static_cast<float>(std::sin(yaw / 2));
    for (int i = 0; i < model.nv; ++i) state.v(i, env) = 0.0f;
  }
};

inline DownstreamTaskConfig seeded(uint64_t seed) {
  DownstreamTaskConfig config;
  config.seed = seed;
  return config;
}

}  // namespace mpyr::rl::testing_assets
