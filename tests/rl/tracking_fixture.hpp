// Shared by the tracking-task tests: the bundled humanoid and motion set, envs of the default
// configuration on a task, and the episode steps an env checkpoint holds.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "bundled_assets.hpp"
#include "nn/checkpoint.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::rl::testing_assets {

struct TrackingFixture {
  engine::Model model = bundled_humanoid();
  std::shared_ptr<const humanoid::MotionLibrary> motions = bundled_motions(model);
  // `envs` environments of the default configuration on `task`
  std::unique_ptr<HumanoidEnv> env_for(std::shared_ptr<TrackingTask> task, int envs) const {
    HumanoidEnvConfig config;
    config.num_envs = envs;
    return std::make_unique<HumanoidEnv>(model, config, std::move(task));
  }
};

// Episode steps of the envs as a checkpoint of the env (saved under "env") holds them.
inline std::vector<int32_t> episode_steps(const nn::Checkpoint& c, int envs) {
  std::vector<double> steps(static_cast<size_t>(envs));
  c.get("env.episode_step", {envs}, std::span<double>(steps));
  return std::vector<int32_t>(steps.begin(), steps.end());
}

}  // namespace mpyr::rl::testing_assets
