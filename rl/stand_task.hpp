// StandTask: the simplest humanoid task — stay upright from a slightly perturbed rest pose. It
// exercises HumanoidEnv end to end (resets, terminations, PPO) without motion data.
// Observation (149): root height, root quaternion (4), hinge angles (69), generalized velocity (75).
// Reward: exp(-40 (z - z_rest)^2) per control step; terminated when the root drops below 0.6 m.
#pragma once

#include "rl/humanoid_env.hpp"

namespace mpyr::rl {

class StandTask final : public HumanoidTask {
 public:
  StandTask(const engine::Model& model, uint64_t seed, double pose_noise = 0.05);
  int obs_dim() const override { return 1 + 4 + (nq_ - 7) + nv_; }
  void begin_episodes(const uint8_t* start, const int64_t* episode_index, engine::BatchState<float>& state) override;
  void observe(const engine::BatchState<float>& state, const int32_t* episode_step, const uint8_t* mask,
               float* observations) override;
  void score(const engine::BatchState<float>& state, const int32_t* episode_step, float* rewards,
             uint8_t* terminated, uint8_t* truncated) override;

 private:
  int nq_, nv_;
  double rest_height_;
  uint64_t seed_;
  double pose_noise_;
};

}  // namespace mpyr::rl
