// SpeedTask (PULSE humanoid_speed): move the root at a target speed along a target direction.
// Goal (2): direction angle theta (world yaw, rad) and speed v* (m/s), drawn every 100-200 control
// steps with theta ~ U[0, 2 pi) and v* ~ U[0, 5]. Goal observation (3): the target direction in
// the root's heading frame (cos, sin of theta - yaw) and v*. Reward, with v the root's horizontal
// velocity and d = (cos theta, sin theta):
//   exp(-0.25 ((v* - v.d)^2 + 0.1 |v - (v.d) d|^2)).
#pragma once

#include "rl/downstream_task.hpp"

namespace mpyr::rl {

struct SpeedTaskConfig {
  double min_speed = 0.0, max_speed = 5.0;  // m/s
  int min_hold = 100, max_hold = 200;       // control steps a goal holds
  double error_scale = 0.25, tangent_weight = 0.1;
};

class SpeedTask final : public DownstreamTask {
 public:
  SpeedTask(const engine::Model& model, const engine::StepConfig& physics,
            std::shared_ptr<const humanoid::MotionLibrary> motions, DownstreamTaskConfig config,
            SpeedTaskConfig speed = {});
  void record(engine::TrajectoryRecorder& recorder) const override;
  std::string name() const override { return "speed"; }
  int goal_observation_dim() const override { return 3; }
  int goal_dim() const override { return 2; }
  // The reward of a root velocity (vx, vy) for a goal (theta, speed).
  double speed_reward(double vx, double vy, double theta, double speed) const;

 protected:
  Schedule schedule() const override { return {speed_.min_hold, speed_.max_hold}; }
  void draw_goals(std::span<const int> envs, std::span<const GoalDraw> draws,
                  const humanoid::MotionFrameBatch& humanoid, float* goals) override;
  void observe_goals(const engine::BatchState<float>& state,
                     const humanoid::MotionFrameBatch& humanoid, const float* goals,
                     const uint8_t* mask, float* out, int stride) override;
  void reward(const engine::BatchState<float>& state, const humanoid::MotionFrameBatch& humanoid,
              const float* goals, float* rewards) override;

 private:
  SpeedTaskConfig speed_;
};

}  // namespace mpyr::rl
