// A pyramid level as the tracking controller (rl/tracking_controller.hpp), decoding through the
// fused runtime (pyramid/pyramid_runtime.hpp): at each top-level boundary the level's latent is
// the mean of its encoder q_l(z | s^p, goal) (the tracking latent controller of the paper's
// tracking table), a sample of that posterior, a sample of the prior p_l(z | s^p) (random
// rollouts, no reference needed), or the prior's mean (what the state alone drives, to measure
// how much the reference adds through the latent); z_l then unfolds through D_l .. D_1 into the env's actions.
// Goals of higher levels (future reference frames) come from the attached TrackingTask.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "nn/tensor.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "rl/tracking_controller.hpp"

namespace mpyr::pyramid {

enum class LatentChoice { EncoderMean, PosteriorSample, PriorSample, PriorMean };

class LevelController final : public rl::TrackingController {
 public:
  LevelController(PyramidModel& model, int level, LatentChoice choice, uint64_t seed = 1);
  void attach_task(rl::TrackingTask& task, const engine::BatchState<float>& state) override {
    task_ = &task;
    state_ = &state;
  }
  void begin_episodes(const uint8_t* started, int num_envs) override;
  void act(const float* observations, int num_envs, float* actions) override;

  // The runtime after the first act() (null before).
  const PyramidRuntime* runtime() const { return runtime_.get(); }

 private:
  void ensure_runtime(int num_envs);
  void choose_latents(const float* observations, int num_envs);

  PyramidModel& model_;
  int level_;
  LatentChoice choice_;
  uint64_t seed_, calls_ = 0;
  rl::TrackingTask* task_ = nullptr;
  const engine::BatchState<float>* state_ = nullptr;
  std::unique_ptr<PyramidRuntime> runtime_;
  std::vector<uint8_t> pending_starts_;
  std::vector<int> deciding_;
  nn::Tensor<float> proprio_, goals_, inputs_, mean_, log_std_, noise_;
};

}  // namespace mpyr::pyramid
