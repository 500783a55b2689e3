// What the distillation of every pyramid level shares as a learner of the run loop
// (rl/run_loop.hpp): the env and its carried step, the pyramid being trained (frozen lower levels
// and the trained top one), the VAE trainer of the top level, the iteration count, the timing of
// an iteration and its log line, the checkpoint (pyramid, Adam moments, iteration, env) and the
// shuffled env order of the update's epochs. A level's learner adds its rollout and the gathering
// of its minibatches (pyramid/level1_distillation.hpp, pyramid/level_distillation.hpp).
// Data parallel (docs/distributed.md): with several ranks each steps its own envs (rank order is env
// order), the env order of an epoch is shuffled over the run's envs as one process would, and a
// minibatch's envs are trained by the ranks that hold them (pyramid/vae_trainer.hpp sums their
// gradients); the rollout figures and episode statistics of the log are the whole run's.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "pyramid/distill_config.hpp"
#include "pyramid/pyramid_model.hpp"
#include "nn/communicator.hpp"
#include "nn/rank_reduce.hpp"
#include "pyramid/vae_trainer.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/run_loop.hpp"

namespace mpyr::pyramid {

struct DistillUpdateStats {
  double reconstruction = 0.0;  // mean over minibatches of the mean L2 reconstruction error
  double kl = 0.0;              // mean KL(q || p) per block
  double ar1 = 0.0;             // mean AR(1) residual norm
  double kl_weight = 0.0, lr = 0.0;
  double grad_norm = 0.0;  // mean global norm before clipping
  double action = 0.0;     // mean action-term error (levels distilled with it)
  int minibatches = 0;

  void add(const VaeStepTerms& terms);  // sums one minibatch's terms
  void finish();                        // the sums to means over the minibatches
};

class DistillationLearner : public rl::Learner {
 public:
  int64_t iterations() const final { return iteration_; }
  rl::IterationResult iterate(rl::LogLine& log, bool last) final;
  void save(nn::Checkpoint& checkpoint) const final;
  void load(const nn::Checkpoint& checkpoint) final;
  // The pyramid alone (every level): what evaluation and export read.
  void save_policy(nn::Checkpoint& checkpoint) const final { model_.save(checkpoint); }

  virtual void collect_rollout() = 0;
  virtual DistillUpdateStats update() = 0;

  PyramidModel& model() { return model_; }
  const DistillConfig& config() const { return config_; }

 protected:
  // model: the frozen lower levels with the trained level (config.level) on top.
  DistillationLearner(rl::HumanoidEnv& env, DistillConfig config, PyramidModel model,
                      nn::Communicator& communicator);

  LatentLevel& trained_level() { return model_.level(model_.num_levels()); }
  // The env's step to act on: resets the env on the first rollout.
  const rl::VecEnvStep& begin_rollout();
  // The scheduled lr and KL weight of this iteration's update, and the step weights.
  DistillUpdateStats scheduled_stats() const;
  VaeWeights weights(const DistillUpdateStats& scheduled) const;
  // env_order_ (the run's envs, every rank's) shuffled for one epoch of this iteration (a stream
  // keyed by purpose, iteration, epoch), the env range [first, last) of minibatch mb of
  // `minibatches` in it, and this rank's envs of that range (local indices, in the range's order).
  void shuffle_envs(uint64_t purpose, int epoch);
  int minibatch_count() const;
  std::pair<int, int> minibatch_envs(int mb, int minibatches) const;
  const std::vector<int>& local_envs(int first, int last);

  // The learner's own log values (its timings and rollout figures), after simulation_s, task_s.
  virtual void log_rollout(rl::LogLine& log) const = 0;
  virtual double rollout_reward_sum() const = 0;

  rl::HumanoidEnv& env_;
  DistillConfig config_;
  PyramidModel model_;
  nn::RankReducer reducer_;
  std::unique_ptr<VaeTrainer> trainer_;
  int num_envs_;     // this rank's
  int global_envs_;  // the run's
  int first_env_;    // the run-wide index of this rank's env 0
  int64_t iteration_ = 0;
  rl::VecEnvStep current_;
  std::vector<int> env_order_;

 private:
  std::vector<int> local_envs_;
  bool started_ = false;
};

}  // namespace mpyr::pyramid
