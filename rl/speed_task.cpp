// SpeedTask goals, observations and reward.
#include "rl/speed_task.hpp"

#include <cmath>
#include <vector>

#include "rl/heading.hpp"

namespace mpyr::rl {

SpeedTask::SpeedTask(const engine::Model& model, const engine::StepConfig& physics,
                     std::shared_ptr<const humanoid::MotionLibrary> motions,
                     DownstreamTaskConfig config, SpeedTaskConfig speed)
    : DownstreamTask(model, physics, std::move(motions), std::move(config)), speed_(speed) {}

double SpeedTask::speed_reward(double vx, double vy, double theta, double speed) const {
  const double dx = std::cos(theta), dy = std::sin(theta);
  const double along = vx * dx + vy * dy;
  const double tx = vx - along * dx, ty = vy - along * dy;
  const double error =
      (speed - along) * (speed - along) + speed_.tangent_weight * (tx * tx + ty * ty);
  return std::exp(-speed_.error_scale * error);
}

void SpeedTask::draw_goals(std::span<const int> envs, std::span<const GoalDraw> draws,
                           const humanoid::MotionFrameBatch&, float* goals) {
  for (size_t i = 0; i < envs.size(); ++i) {
    float* goal = goals + static_cast<size_t>(envs[i]) * 2;
    goal[0] = static_cast<float>(draws[i].uniform(0, 0.0, 2.0 * M_PI));
    goal[1] = static_cast<float>(draws[i].uniform(1, speed_.min_speed, speed_.max_speed));
  }
}

void SpeedTask::observe_goals(const engine::BatchState<float>&,
                              const humanoid::MotionFrameBatch& humanoid, const float* goals,
                              const uint8_t* mask, float* out, int stride) {
  for (int e = 0; e < humanoid.num_envs; ++e) {
    if (mask && !mask[e]) continue;
    const float* goal = goals + static_cast<size_t>(e) * 2;
    double lx, ly;
    RootHeading(humanoid, e).to_local(std::cos(goal[0]), std::sin(goal[0]), lx, ly);
    float* row = out + static_cast<size_t>(e) * stride;
    row[0] = static_cast<float>(lx);
    row[1] = static_cast<float>(ly);
    row[2] = goal[1];
  }
}

void SpeedTask::reward(const engine::BatchState<float>&, const humanoid::MotionFrameBatch& humanoid,
                       const float* goals, float* rewards) {
  for (int e = 0; e < humanoid.num_envs; ++e) {
    const float* goal = goals + static_cast<size_t>(e) * 2;
    rewards[e] = static_cast<float>(speed_reward(humanoid.at(humanoid.body_linear_velocity, 0, e),
                                                 humanoid.at(humanoid.body_linear_velocity, 1, e),
                                                 goal[0], goal[1]));
  }
}

void SpeedTask::record(engine::TrajectoryRecorder& recorder) const {
  // a marker 1 m from the root along the target direction, and the target speed as a channel
  const int n = recorder.trajectory().env_count;
  const humanoid::MotionFrameBatch& h = humanoid();
  std::vector<float> poses(static_cast<size_t>(n) * 7, 0.0f), speeds(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) {
    const auto g = goal(e);
    float* p = poses.data() + static_cast<size_t>(e) * 7;
    p[0] = static_cast<float>(h.at(h.body_position, 0, e) + std::cos(g[0]));
    p[1] = static_cast<float>(h.at(h.body_position, 1, e) + std::sin(g[0]));
    p[2] = 0.05f;
    p[3] = 1.0f;
    speeds[static_cast<size_t>(e)] = g[1];
  }
  recorder.capture_object("target direction", engine::GeomType::Sphere, {0.05f, 0.0f, 0.0f},
                          {0.2f, 0.7f, 0.3f, 1.0f}, poses);
  recorder.capture_channel("target_speed", speeds);
}

}  // namespace mpyr::rl
