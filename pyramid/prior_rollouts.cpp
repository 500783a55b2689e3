// Prior-driven rollouts and their summary statistics.
#include "pyramid/prior_rollouts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "engine/trajectory.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid {

SampleRolloutSummary sample_rollouts(const engine::Model& model,
                                     std::shared_ptr<const humanoid::MotionLibrary> motions,
                                     rl::HumanoidEnvConfig env_config,
                                     rl::TrackingController& controller, int rollouts,
                                     double seconds, uint64_t seed, double control_dt,
                                     const std::optional<rl::TrackingRecording>& recording) {
  const int steps = static_cast<int>(std::lround(seconds / control_dt));
  rl::TrackingTaskConfig task_config;
  task_config.seed = seed;
  task_config.control_dt = control_dt;
  task_config.free_run = true;
  env_config.num_envs = rollouts;
  env_config.max_episode_steps = steps + 1;  // never reached: one episode per rollout
  auto task = std::make_shared<rl::TrackingTask>(model, motions, task_config);
  rl::HumanoidEnv env(model, env_config, task);
  controller.attach_task(*task, env.state());
  const int nu = env.action_dim();
  std::vector<float> actions(static_cast<size_t>(rollouts) * nu), previous(actions.size());
  std::vector<double> path(rollouts, 0.0),
      min_height(rollouts, std::numeric_limits<double>::infinity());
  std::vector<double> last_x(rollouts), last_y(rollouts);
  double action_delta = 0.0;
  rl::VecEnvStep step = env.reset(seed);
  std::vector<uint8_t> started(static_cast<size_t>(rollouts), 1);
  controller.begin_episodes(started.data(), rollouts);
  const engine::BatchState<float>& state = env.state();
  const auto root = [&](int coord, int e) {
    return static_cast<double>(state.qpos[static_cast<size_t>(coord) * state.stride + e]);
  };
  for (int e = 0; e < rollouts; ++e) {
    last_x[e] = root(0, e);
    last_y[e] = root(1, e);
  }
  SampleRolloutSummary summary;
  std::vector<uint8_t> alive(static_cast<size_t>(rollouts), 1);
  const int recorded = recording ? std::min(recording->clips, rollouts) : 1;
  engine::TrajectoryRecorder recorder(model, recorded, control_dt);
  std::vector<float> heights(static_cast<size_t>(recorded));
  if (recording) {
    recorder.set_label(recording->label);
    recorder.capture(state);
    for (int e = 0; e < recorded; ++e)
      heights[static_cast<size_t>(e)] = static_cast<float>(root(2, e));
    recorder.capture_channel("root_height", heights);
  }
  for (int t = 0; t < steps; ++t) {
    controller.act(step.observations.data(), rollouts, actions.data());
    if (t > 0)
      for (size_t i = 0; i < actions.size(); ++i)
        action_delta += std::fabs(actions[i] - previous[i]);
    previous = actions;
    step = env.step(actions.data());
    for (int e = 0; e < rollouts; ++e) {
      if (!alive[static_cast<size_t>(e)]) continue;
      if (step.terminated[static_cast<size_t>(e)] || step.truncated[static_cast<size_t>(e)]) {
        // only a flagged (diverged) lane ends a free-run episode early; the env restarts it
        // elsewhere, so the rollout's figures stop at its last valid state
        alive[static_cast<size_t>(e)] = 0;
        ++summary.diverged;
        continue;
      }
      const double x = root(0, e), y = root(1, e), z = root(2, e);
      path[e] += std::hypot(x - last_x[e], y - last_y[e]);
      last_x[e] = x;
      last_y[e] = y;
      min_height[e] = std::min(min_height[e], z);
    }
    if (recording) {
      recorder.capture(state);
      for (int e = 0; e < recorded; ++e)
        heights[static_cast<size_t>(e)] = static_cast<float>(root(2, e));
      recorder.capture_channel("root_height", heights);
    }
  }
  if (recording) {
    recorder.write(recording->path);
    std::fprintf(stderr, "probe sample: trajectory %s (%d rollouts)\n", recording->path.c_str(),
                 recorded);
  }
  summary.rollouts = rollouts;
  summary.steps = steps;
  double sum = 0.0, squares = 0.0;
  summary.min_root_height_m = std::numeric_limits<double>::infinity();
  int measured = 0;  // rollouts with at least one valid step
  for (int e = 0; e < rollouts; ++e) {
    sum += path[e];
    squares += path[e] * path[e];
    summary.min_root_height_m = std::min(summary.min_root_height_m, min_height[e]);
    if (std::isfinite(min_height[e])) {
      summary.min_root_height_mean_m += min_height[e];
      ++measured;
    }
    summary.falls += min_height[e] < summary.fall_height_m || !alive[static_cast<size_t>(e)];
  }
  if (measured > 0) summary.min_root_height_mean_m /= measured;
  summary.path_mean_m = sum / rollouts;
  summary.path_std_m =
      std::sqrt(std::max(0.0, squares / rollouts - summary.path_mean_m * summary.path_mean_m));
  summary.speed_mean_m_s = summary.path_mean_m / (steps * control_dt);
  summary.action_delta =
      steps > 1 ? action_delta / (static_cast<double>(steps - 1) * rollouts * nu) : 0.0;
  return summary;
}

}  // namespace mpyr::pyramid
