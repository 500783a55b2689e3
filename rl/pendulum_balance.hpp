// A small control task on the engine for testing PPO: balance an inverted pendulum (one hinge on
// the world, torque actuation) batched over envs with Simulator<float>. Each env holds its
// actions for a fixed number of control steps (1, 2, 3, ... round-robin over envs when asked),
// so one batch exercises mixed decision durations.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/step.hpp"
#include "rl/vec_env.hpp"

namespace mpyr::rl {

struct PendulumBalanceConfig {
  int num_envs = 64;
  int substeps = 2;                 // physics steps of 1/120 s per control step (60 Hz control)
  int max_episode_steps = 200;      // control steps, then truncation
  double max_torque = 3.0;          // N m at |action| = 1; gravity torque peaks near 3.7 N m
  double termination_angle = 0.8;   // rad from upright
  double initial_angle = 0.2;       // rad: start uniform in +-initial_angle
  double initial_speed = 0.5;       // rad/s: start uniform in +-initial_speed
  // Decision durations in control steps, assigned to env e as durations[e % size].
  std::vector<int> durations = {1};
};

// Observation (3): sin θ, cos θ, θ̇ (rad/s); θ = 0 is upright. Action (1): torque / max_torque,
// clipped to [-1, 1]. Reward per control step: 1 - (θ / termination_angle)^2 - 0.01 a^2, so an
// episode that balances to the time limit returns close to max_episode_steps.
class PendulumBalance final : public VecEnv {
 public:
  explicit PendulumBalance(PendulumBalanceConfig config);
  int num_envs() const override { return config_.num_envs; }
  int obs_dim() const override { return 3; }
  int action_dim() const override { return 1; }
  VecEnvStep reset(uint64_t seed) override;
  VecEnvStep step(const float* actions) override;

  const PendulumBalanceConfig& config() const { return config_; }
  // Completed episodes since reset(), and the mean of their (undiscounted) returns.
  int64_t episodes() const { return episodes_; }
  double mean_episode_return() const { return episodes_ ? return_sum_ / episodes_ : 0.0; }
  void clear_episode_stats() { episodes_ = 0, return_sum_ = 0.0; }

 private:
  void start_episode(int env);
  void observe(int env, float* row) const;
  VecEnvStep view() const;

  PendulumBalanceConfig config_;
  engine::Simulator<float> simulator_;
  engine::BatchState<float> state_;
  uint64_t seed_ = 0;
  std::vector<float> observations_, final_observations_, rewards_, held_action_;
  std::vector<uint8_t> terminated_, truncated_, decision_mask_;
  std::vector<int32_t> episode_step_, decision_step_, episode_index_;
  std::vector<double> episode_return_;
  int64_t episodes_ = 0;
  double return_sum_ = 0.0;
};

}  // namespace mpyr::rl
