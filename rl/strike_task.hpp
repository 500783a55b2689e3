// StrikeTask (ASE / PULSE humanoid_strike): knock over a standing target. The scene is the
// humanoid composed with assets/strike_target.xml (a free box simulated by the engine, with
// contacts against the humanoid and the ground). At each episode start the target stands upright
// at a random yaw, 0.5-1.5 m from the root with probability 0.5, else 1.5-10 m, in a random
// direction. Goal observation (15): the target's position relative to the root in the heading
// frame with its absolute height (3), its rotation in the heading frame as two columns (6), its
// linear and angular velocity in the heading frame (3 + 3). Reward, with u the target's up axis,
// v_dir the root's horizontal velocity toward the target:
//   0.6 max(1 - u_z, 0) + 0.4 exp(-4 max(1 - v_dir, 0)^2) (the second term 0 when v_dir <= 0),
//   and 1 while the target is down (u_z < 0.2).
// Terminated by a fall, or when a body other than the strike bodies (R_Hand, R_Wrist, R_Elbow)
// pushes the target with more than 50 N (the engine's contact forces).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rl/downstream_task.hpp"

namespace mpyr::rl {

struct StrikeTaskConfig {
  std::string target_body = "target";
  std::vector<std::string> strike_bodies = {"R_Hand", "R_Wrist", "R_Elbow"};
  double near_probability = 0.5, near_min = 0.5, near_max = 1.5, far_max = 10.0;  // m
  double target_speed = 1.0;  // m/s toward the target that the velocity term asks for
  double down_up_z = 0.2;     // the target is down when its up axis' z is below this
  double foul_force = 50.0;   // N from a non-strike body that ends the episode
  double rotation_weight = 0.6, velocity_weight = 0.4, velocity_scale = 4.0;
};

class StrikeTask final : public DownstreamTask {
 public:
  // model: the humanoid composed with the target (engine::load_scene).
  StrikeTask(const engine::Model& model, const engine::StepConfig& physics,
             std::shared_ptr<const humanoid::MotionLibrary> motions, DownstreamTaskConfig config,
             StrikeTaskConfig strike = {});
  std::string name() const override { return "strike"; }
  int goal_observation_dim() const override { return 15; }
  int goal_dim() const override { return 0; }
  // The target's qpos / qvel addresses (free joint) in the scene.
  int target_qpos() const { return target_qpos_; }
  int target_dof() const { return target_dof_; }
  // The up axis' z of env e's target (1 standing, 0 lying).
  double target_up_z(const engine::BatchState<float>& state, int env) const;

 protected:
  Schedule schedule() const override { return {1 << 30, 1 << 30}; }  // no goal to redraw
  void draw_goals(std::span<const int>, std::span<const GoalDraw>,
                  const humanoid::MotionFrameBatch&, float*) override {}
  void place_objects(std::span<const int> envs, std::span<const GoalDraw> draws,
                     const humanoid::MotionFrameBatch& humanoid,
                     engine::BatchState<float>& state) override;
  void observe_goals(const engine::BatchState<float>& state,
                     const humanoid::MotionFrameBatch& humanoid, const float* goals,
                     const uint8_t* mask, float* out, int stride) override;
  void reward(const engine::BatchState<float>& state, const humanoid::MotionFrameBatch& humanoid,
              const float* goals, float* rewards) override;
  void extra_terminations(const engine::BatchState<float>& state, uint8_t* terminated,
                          uint8_t* truncated) override;

 private:
  StrikeTaskConfig strike_;
  int target_body_, target_qpos_, target_dof_;
  std::vector<int> foul_bodies_;  // humanoid bodies other than the strike bodies
  std::vector<double> force_;
};

}  // namespace mpyr::rl
