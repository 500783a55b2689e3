// A tracking controller: whatever turns tracking observations (proprioception s^p followed by the
// reference observation, rl/tracking_task.hpp) into the env's actions for a whole batch: the
// teacher policy, or a pyramid level through its decoders. The tracking evaluator and the
// pyramid's distillation drive every controller through this one interface.
#pragma once

#include <cstdint>

#include "engine/batch_state.hpp"
#include "rl/gaussian_policy.hpp"

namespace mpyr::rl {

class TrackingTask;

class TrackingController {
 public:
  virtual ~TrackingController() = default;
  // The task and batch state of the env the controller drives, before the first act(): a
  // controller that reads more of the reference than the observation holds (a higher pyramid
  // level's future frames) asks the task. Ignored by default.
  virtual void attach_task(TrackingTask& /*task*/, const engine::BatchState<float>& /*state*/) {}
  // Envs with started[e] != 0 begin a new episode before the next act() (every env on the
  // first call): a controller with per-env state (a running latent block) refreshes it there.
  virtual void begin_episodes(const uint8_t* /*started*/, int /*num_envs*/) {}
  // observations [num_envs, obs_dim] -> actions [num_envs, action_dim] (the env's action space).
  virtual void act(const float* observations, int num_envs, float* actions) = 0;
};

// The teacher (or any GaussianPolicy trained on tracking) as a controller: its mean action.
class PolicyTrackingController final : public TrackingController {
 public:
  explicit PolicyTrackingController(GaussianPolicy& policy) : policy_(policy) {}
  void act(const float* observations, int num_envs, float* actions) override {
    policy_.act_mean(observations, num_envs, actions);
  }

 private:
  GaussianPolicy& policy_;
};

}  // namespace mpyr::rl
