// Closed-loop distillation of pyramid level 1 from the tracking teacher (paper, "Teacher
// Supervision and Base Latent Interface" and appendix "Closed-Loop Interface Distillation";
// PULSE): the student acts at every control step (z ~ q1(z | s^p, g) reparameterised, decoded by
// D1 through the fused runtime, stepped by the engine) and the frozen teacher labels every visited
// state with its mean action (DAgger without teacher rollouts: one simulation). An update runs
// `epochs` passes over the rollout in minibatches of whole env sequences and minimises
//   L = (1/B) sum_b ||D1(z_b, s^p_b) - a^T_b||_2 + beta(t) (1/B) sum_b KL(q1 || p1)
//       + w_ar (1/P) sum_pairs ||mu_b - phi mu_(b-1)||_2
// with Adam and global grad-norm clipping over encoder, prior and decoder
// (pyramid/vae_trainer.hpp). A learner of the shared run loop (pyramid/distillation_learner.hpp);
// its checkpoint holds the level, Adam moments and the env.
#pragma once

#include <memory>
#include <vector>

#include "nn/adam.hpp"
#include "nn/tensor.hpp"
#include "pyramid/distill_config.hpp"
#include "pyramid/distillation_learner.hpp"
#include "pyramid/pyramid_model.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "pyramid/vae_trainer.hpp"
#include "rl/gaussian_policy.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/run_loop.hpp"

namespace mpyr::pyramid {

class Level1Distillation final : public DistillationLearner {
 public:
  // env: a tracking env (observations s^p then the reference observation); teacher: the frozen
  // teacher's policy over the same observations and actions; communicator: the ranks of a
  // data-parallel run (pyramid/distillation_learner.hpp).
  Level1Distillation(rl::HumanoidEnv& env, rl::GaussianPolicy& teacher, DistillConfig config,
                     nn::Communicator& communicator = nn::single_process());

  void collect_rollout() override;
  DistillUpdateStats update() override;

  // Rollout statistics of the last collect_rollout() (the sums over every rank's envs).
  struct RolloutStats {
    double reward_sum = 0.0;
    double action_error_sum = 0.0;  // sum over steps and envs of ||student - teacher||_2
    double teacher_s = 0.0, student_s = 0.0;
  };
  const RolloutStats& rollout_stats() const { return rollout_; }

 private:
  LatentLevel& level() { return model_.level(1); }
  void log_rollout(rl::LogLine& log) const override;
  double rollout_reward_sum() const override { return rollout_.reward_sum; }

  rl::GaussianPolicy& teacher_;
  LevelSpec spec_;
  int obs_dim_, action_dim_;
  std::vector<uint8_t> continues_next_;  // [num_envs]: the next step continues the episode
  RolloutStats rollout_;

  // Rollout storage, time-major [horizon * num_envs, width].
  nn::Tensor<float> obs_, labels_, noise_;
  std::vector<uint8_t> continues_;
  // Rollout step buffers [num_envs, width].
  nn::Tensor<float> mean_, log_std_, proprio_, actions_;
  std::unique_ptr<PyramidRuntime> runtime_;  // the student's decoding path
  // Minibatch buffers [minibatch, width].
  nn::Tensor<float> mb_obs_, mb_labels_, mb_noise_;
  std::vector<uint8_t> mb_continues_;
};

}  // namespace mpyr::pyramid
