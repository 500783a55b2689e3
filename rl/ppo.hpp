// PPO over semi-Markov decisions, CleanRL-shaped: collect_rollout() steps the batched env and
// fills the rollout storage at decision times only; update() runs SMDP GAE and the clipped-ratio
// epochs over shuffled minibatches of decisions with Adam and global grad-norm clipping.
#pragma once

#include <cstdint>
#include <vector>

#include "nn/adam.hpp"
#include "nn/checkpoint.hpp"
#include "nn/communicator.hpp"
#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"
#include "nn/rank_reduce.hpp"
#include "nn/tensor.hpp"
#include "rl/gaussian_policy.hpp"
#include "rl/imitation_loss.hpp"
#include "rl/ppo_config.hpp"
#include "rl/ppo_loss.hpp"
#include "rl/rollout_storage.hpp"
#include "rl/vec_env.hpp"

namespace mpyr::rl {

// With several ranks every figure is of the whole run (every rank's envs).
struct PpoUpdateStats {
  int64_t env_steps = 0;       // control steps collected in this iteration, all envs
  int64_t decisions = 0;       // completed decisions trained on
  int minibatches = 0;         // optimizer steps
  PpoLossTerms loss;           // means over the minibatches of the update
  double grad_norm = 0.0;      // mean global norm before clipping
  double mean_reward = 0.0;    // mean per-step reward of the rollout
  ImitationTerms imitation;    // means over the minibatches (zero without imitation)
  double imitation_coef = 0.0; // its weight in this update
  double lr_factor = 1.0;      // the adaptive learning-rate factor after this update (desired_kl)
  // With a selector: completed decisions per choice [choices], and the option cost per decision
  // in effect for this rollout (config.option_cost times the ramp).
  std::vector<int64_t> choice_counts;
  double option_cost = 0.0;
};

// The policy (rl/gaussian_policy.hpp): actor MLP (SiLU) from the normalised observation to the
// Gaussian mean, the fixed config.log_std for every action dimension, the observation
// normaliser. Critic: a separate MLP (SiLU) to one value.
// Observations are normalised with running statistics updated from every decision's raw
// observation before it is used, clipped to [-obs_clip, obs_clip]; the storage keeps the
// normalised rows, so the first epoch's ratios are exactly 1.
// With config.selector_choices = K (Mixture of Interfaces) the env's action rows are
// [K blocks of the Gaussian part | choice]: a decision draws g from the selector, its residual
// from the Gaussian, and its log-probability is log p(g) + log N(block g) (the other blocks held at
// the mean, without effect); PPO's ratio, entropy (the selector's; the Gaussian's is constant)
// and gradients follow from that joint likelihood.
//
// Data parallel (docs/distributed.md): with a communicator of N ranks, each rank steps its own envs
// (num_envs of them: rank r's are the global envs after those of ranks 0..r-1) and the learner
// behaves as one PPO over all of them. The observation statistics take every rank's rows; the
// action noise of a step is the one stream of the whole batch, each rank drawing at its rows'
// offset; the update shuffles the global decision indices (rank order, env-major) exactly as one
// process would, each rank computes the gradient of its members of a minibatch with the
// minibatch's global size in the means, and the gradients and loss terms are summed over ranks in
// rank order (nn/rank_reduce.hpp) before clipping, Adam and the adaptive rate, so the networks
// stay identical on every rank. Every rank calls collect_rollout and update together.
class Ppo {
 public:
  Ppo(int obs_dim, int action_dim, int num_envs, PpoConfig config,
      nn::Communicator& communicator = nn::single_process());

  // Resets env on the first call (with config.seed), then continues where the last rollout
  // stopped, running decisions included.
  void collect_rollout(VecEnv& env);
  PpoUpdateStats update();
  PpoUpdateStats iterate(VecEnv& env) {
    collect_rollout(env);
    return update();
  }

  // Continue from an env restored from a checkpoint (instead of resetting it on the first
  // rollout): `current` is the env's last output; decisions running across the boundary come
  // from load_learner.
  void resume(const VecEnvStep& current) {
    current_ = current;
    started_ = true;
  }

  // The policy's mean action for raw observations [batch, obs_dim] (statistics not updated).
  void act_deterministic(const float* raw_obs, int batch, float* actions) {
    policy_.act_mean(raw_obs, batch, actions);
  }

  // Learner state as named tensors: ppo.actor.*, ppo.critic.* (nn/state_io layout), their Adam
  // moments, the observation statistics, ppo.iteration and the decisions running across the
  // rollout boundary (ppo.carried.*, RolloutStorage::save_carried). The env is not included: a
  // resumed run matches an uninterrupted one when the env is restored too (rl::PpoLearner does).
  void save_learner(nn::Checkpoint& checkpoint) const;
  // Throws nn::CheckpointError naming the tensor when one is missing or has another shape.
  void load_learner(const nn::Checkpoint& checkpoint);
  // What acting needs, for shipping a trained policy: the GaussianPolicy's tensors and
  // ppo.iteration. load_policy() reads those from a policy file or a full learner checkpoint.
  void save_policy(nn::Checkpoint& checkpoint) const;
  void load_policy(const nn::Checkpoint& checkpoint);
  // A new run that starts from a trained policy (fine-tuning): the actor and its observation
  // statistics from `checkpoint` (a policy file or learner checkpoint of the same shapes); the
  // critic, the optimisers and the iteration count stay those of a fresh learner.
  void start_from_policy(const nn::Checkpoint& checkpoint) { policy_.load_into(checkpoint); }

  const PpoConfig& config() const { return config_; }
  nn::Communicator& communicator() const { return reducer_.communicator(); }
  // The run's env count over every rank (num_envs with one rank).
  int global_envs() const { return global_envs_; }
  double lr_factor() const { return lr_factor_; }
  int64_t iterations() const { return iteration_; }
  GaussianPolicy& policy() { return policy_; }
  const GaussianPolicy& policy() const { return policy_; }
  nn::Mlp<float>& actor() { return policy_.actor(); }
  nn::Mlp<float>& critic() { return critic_; }
  const nn::RunningNormalizer& normalizer() const { return policy_.normalizer(); }
  const RolloutStorage& storage() const { return storage_; }
  // Budgeted MoI: the ramp in [0, 1] the option cost is applied with (in the learner checkpoint).
  double option_cost_ramp() const { return option_cost_ramp_; }

 private:
  // Normalised observation rows of the listed envs from a [num_envs, obs_dim] batch, into
  // gathered_obs_; optionally updates the statistics with the raw rows first (every rank's, and
  // then acting_offset_ is where this rank's rows start in the step's batch over ranks).
  void gather_normalized(const float* batch_obs, const std::vector<int>& envs, int count, bool update_stats);
  // This minibatch's gradients and loss terms summed over ranks (in rank order).
  void sum_over_ranks(PpoLossTerms& terms, ImitationTerms& imitation);

  PpoConfig config_;
  nn::RankReducer reducer_;
  int obs_dim_, action_dim_, num_envs_;
  int global_envs_;
  int64_t acting_offset_ = 0;
  GaussianPolicy policy_;
  int gaussian_dim_, choices_;  // the policy's Gaussian width and selector choices (0: none)
  nn::Mlp<float> critic_;
  nn::Adam<float> actor_adam_, critic_adam_, selector_adam_;
  double option_cost_ramp_ = 0.0;
  RolloutStorage storage_;

  bool started_ = false;
  VecEnvStep current_;
  int64_t iteration_ = 0;
  double lr_factor_ = 1.0;  // adaptive learning-rate factor (config.desired_kl), in the checkpoint
  double rollout_reward_sum_ = 0.0;

  // Rollout buffers: per env [num_envs, ...] and gathered over the envs that act at a step.
  std::vector<int> acting_envs_;
  nn::Tensor<float> gathered_raw_, gathered_obs_, noise_, sampled_, scored_;
  std::vector<float> gathered_log_prob_;
  std::vector<int> gathered_choice_;
  std::vector<uint8_t> columns_;  // [num_envs, action_dim] columns in effect, when any are not
  std::vector<float> costed_rewards_;
  nn::Tensor<float> batch_obs_, batch_actions_, batch_guides_;
  std::vector<float> batch_log_prob_, batch_value_, truncation_value_, next_value_;
  // Update buffers, sized for the largest minibatch.
  std::vector<int32_t> order_;
  std::vector<float> flat_advantage_;
  nn::Tensor<float> mb_obs_, mb_actions_, mb_gaussian_, mb_guides_, d_mean_, d_logits_;
  std::vector<int> mb_choice_;
  std::vector<int> mb_slots_;  // the minibatch rows' storage slots
  std::vector<int> mb_flat_;   // the minibatch rows' global decision indices (this rank's)
  std::vector<float> local_advantage_;  // this rank's advantages, before the gather over ranks
  std::vector<float> mb_old_log_prob_, mb_old_value_, mb_return_, mb_advantage_, mb_log_prob_, mb_entropy_,
      d_log_prob_, d_value_, d_entropy_;
};

}  // namespace mpyr::rl
