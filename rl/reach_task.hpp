// ReachTask (PULSE humanoid_reach): bring the right hand to a target point. Goal (3): the target's
// world position, drawn every 50-100 control steps at the root's horizontal position plus
// x, y ~ U[-1, 1] m, at height z ~ U[0.2, 2.0] m. Goal observation (3): target minus root
// position in the root's heading frame. Reward exp(-4 |p_hand - p_target|^2).
#pragma once

#include "rl/downstream_task.hpp"

namespace mpyr::rl {

struct ReachTaskConfig {
  std::string hand = "R_Hand";                // SMPL body
  double reach = 1.0;                         // m: |x|, |y| of the target around the root
  double min_height = 0.2, max_height = 2.0;  // m
  int min_hold = 50, max_hold = 100;          // control steps a target holds
  double error_scale = 4.0;
};

class ReachTask final : public DownstreamTask {
 public:
  ReachTask(const engine::Model& model, const engine::StepConfig& physics,
            std::shared_ptr<const humanoid::MotionLibrary> motions, DownstreamTaskConfig config,
            ReachTaskConfig reach = {});
  void record(engine::TrajectoryRecorder& recorder) const override;
  std::string name() const override { return "reach"; }
  int goal_observation_dim() const override { return 3; }
  int goal_dim() const override { return 3; }
  int hand_body() const { return hand_; }  // SMPL index

 protected:
  Schedule schedule() const override { return {reach_.min_hold, reach_.max_hold}; }
  void draw_goals(std::span<const int> envs, std::span<const GoalDraw> draws,
                  const humanoid::MotionFrameBatch& humanoid, float* goals) override;
  void observe_goals(const engine::BatchState<float>& state,
                     const humanoid::MotionFrameBatch& humanoid, const float* goals,
                     const uint8_t* mask, float* out, int stride) override;
  void reward(const engine::BatchState<float>& state, const humanoid::MotionFrameBatch& humanoid,
              const float* goals, float* rewards) override;

 private:
  ReachTaskConfig reach_;
  int hand_;
};

}  // namespace mpyr::rl
