// The closed-loop rollout of the interpolation and transition probes: num_envs envs start on a
// clip's reference state at time 0 (a TrackingTask in free-run mode, so nothing terminates or
// truncates; the reference holds its last frame past the clip's end), and at every control step
// the caller writes z_M for the envs at a level-M boundary (top_latents(), e.g. from encoder()),
// then step() unfolds it through D_M .. D_1 (PyramidRuntime, as LevelController does) into the
// teacher's actions and steps the physics. bodies() are the simulated body frames after the last
// step (or the reset), for features. An env whose physics diverges (a flagged lane) restarts at
// the clip's start as under the tracking evaluator: a new block begins and episode_step() counts
// from 0 again; diverged() says so (what such an env shows after it is not the probe's motion).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/clip_encoder.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid {

class ProbeRollout {
 public:
  // env: physics settings (num_envs and the episode cap are the rollout's: steps + 1).
  ProbeRollout(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
               rl::HumanoidEnvConfig env, PyramidModel& pyramid, int level, int start_clip,
               int num_envs, int steps, uint64_t seed);

  int num_envs() const { return runtime_.num_envs(); }
  int horizon() const { return runtime_.top_horizon(); }
  int steps_done() const { return steps_done_; }
  // [num_envs]: envs whose z_M must be written before the next step().
  std::span<const uint8_t> boundary() const { return runtime_.top_boundary(); }
  float* top_latents() { return runtime_.top_latents(); }
  // Control steps since env's top block began (0 .. H - 1), before the next step: a level-l
  // boundary where it is a multiple of H_l.
  int block_step(int env) const { return runtime_.block_step(env); }
  // A residual [num_envs, latent_dim(level)] added to z_level each time it is decoded (level
  // 1 .. top - 1; PyramidRuntime::set_residual); the caller owns it, null removes it.
  void set_residual(int level, const float* residual) { runtime_.set_residual(level, residual); }
  ClipEncoder& encoder() { return encoder_; }
  // Tracking observations of the current state [num_envs, 934] and the simulated bodies.
  const float* observations() const { return step_.observations.data(); }
  int obs_width() const { return task_->obs_dim(); }
  const humanoid::MotionFrameBatch& bodies() const { return bodies_; }
  const engine::BatchState<float>& state() const { return env_.state(); }
  double control_dt() const { return task_->config().control_dt; }
  // Whether env's episode has ended (a diverged, flagged lane) since the start.
  bool diverged(int env) const { return diverged_[static_cast<size_t>(env)] != 0; }
  // Control steps since env's episode began: steps_done() unless it restarted.
  int episode_step(int env) const { return episode_step_[static_cast<size_t>(env)]; }

  void step();

 private:
  const engine::Model& model_;
  humanoid::HingeLayout layout_;
  std::shared_ptr<rl::TrackingTask> task_;
  rl::HumanoidEnv env_;
  PyramidRuntime runtime_;
  ClipEncoder encoder_;
  rl::VecEnvStep step_;
  humanoid::MotionFrameBatch bodies_;
  std::vector<float> proprio_, actions_;
  std::vector<uint8_t> diverged_, ended_;
  std::vector<int> episode_step_;
  int steps_done_ = 0;
};

}  // namespace mpyr::pyramid
