// Rollout storage of semi-Markov transitions (paper appendix, "Semi-Markov Formulation" and
// "Implementation of Rollout Storage"): one slot per policy decision, per environment, holding
// (o_n, z_n, log pi_old, V_old, r̄_n, γ̄_n, bootstrap value), filled while the simulator steps.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"
#include "nn/tensor.hpp"

namespace mpyr::rl {

// Decisions of different lengths across environments are stored compactly: env e's decisions
// occupy slots [e * slots_per_env, e * slots_per_env + count(e)), in decision order, so GAE runs
// over a contiguous sequence per env. A decision still running when a rollout ends is carried
// into slot 0 of the next rollout (its accumulated reward continues there), so every simulator
// step's reward belongs to exactly one stored decision. Every buffer is sized at construction;
// the per-step calls allocate nothing.
class RolloutStorage {
 public:
  // horizon: simulator (control) steps per env per rollout; gamma: per-step discount.
  // with_guides: also keep a guide action per decision (VecEnvStep::guide_actions).
  RolloutStorage(int num_envs, int horizon, int obs_dim, int action_dim, double gamma, bool with_guides = false);

  // Starts a rollout: decisions completed in the previous one are dropped, a decision still
  // running moves to slot 0 of its env.
  void begin_rollout();
  // Before step t: every env with decision_mask[e] != 0 closes its running decision (if any; its
  // successor's value becomes its bootstrap value) and opens a new one from row e of the batch
  // arrays obs [num_envs, obs_dim], actions [num_envs, action_dim], log_probs and values
  // [num_envs], and guides [num_envs, action_dim] (read only when built with_guides). Rows of
  // other envs are not read.
  // columns [num_envs, action_dim] (VecEnvStep::decision_columns), when given, are kept per
  // decision (columns(slot)); without them every column counts.
  void begin_decisions(const uint8_t* decision_mask, const float* obs, const float* actions,
                       const float* log_probs, const float* values, const float* guides = nullptr,
                       const uint8_t* columns = nullptr);
  // After step t: adds gamma^m * reward to each env's running decision (m = steps it has run).
  // A terminated episode closes it with γ̄ = 0; a truncated one closes it with γ̄ = gamma^m (m
  // now counting this step) and bootstrap value truncation_values[e] = V(final observation),
  // read only where truncated. Otherwise γ̄ = gamma^m is kept up to date as the decision runs.
  // Throws std::logic_error if an env steps with no running decision.
  void add_step(const float* rewards, const uint8_t* terminated, const uint8_t* truncated,
                const float* truncation_values);
  // After the last step: envs with next_decision_mask[e] != 0 have finished their decision at
  // the rollout boundary and bootstrap from next_values[e] = V(o_T); the others keep theirs
  // running (carried over). Then builds the list of completed decisions.
  void end_rollout(const uint8_t* next_decision_mask, const float* next_values);

  // The decisions still running after end_rollout (carried into the next rollout) as named
  // tensors under prefix, so a resumed run continues them exactly: each running env's
  // observation, action, columns, guide, log-probability, value, reward sum, discounts and
  // duration so far. load_carried() makes them slot 0 of the next rollout; it throws
  // nn::CheckpointError naming the tensor on another shape.
  void save_carried(nn::Checkpoint& checkpoint, const std::string& prefix) const;
  void load_carried(const nn::Checkpoint& checkpoint, const std::string& prefix);

  int num_envs() const { return num_envs_; }
  int horizon() const { return horizon_; }
  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }
  int slots_per_env() const { return slots_per_env_; }
  double gamma() const { return gamma_; }
  // Completed decisions of env e in this rollout (valid after end_rollout).
  int count(int env) const { return closed_[static_cast<size_t>(env)]; }
  // Flat slot indices of every completed decision, env-major (valid after end_rollout).
  std::span<const int32_t> completed() const {
    return {completed_.data(), static_cast<size_t>(num_completed_)};
  }
  // decision_mask(t)[e]: whether env e made a decision before step t of this rollout.
  std::span<const uint8_t> decision_mask(int step) const {
    return {step_decision_mask_.data() + static_cast<size_t>(step) * num_envs_,
            static_cast<size_t>(num_envs_)};
  }

  // Per-slot fields; slot = env * slots_per_env + n.
  int slot(int env, int decision) const { return env * slots_per_env_ + decision; }
  const float* observation(int slot) const { return observations_.row(slot); }
  const float* action(int slot) const { return actions_.row(slot); }
  const float* guide(int slot) const { return guides_.row(slot); }  // only when built with_guides
  // The decision's columns that take effect [action_dim]; null when every column does.
  const uint8_t* columns(int slot) const {
    return columns_.empty() ? nullptr : columns_.data() + static_cast<size_t>(slot) * action_dim_;
  }
  std::span<const float> log_probs() const { return log_probs_; }
  std::span<const float> values() const { return values_; }
  std::span<const float> reward_sums() const { return reward_sums_; }      // r̄_n
  std::span<const float> discounts() const { return discounts_; }          // γ̄_n
  std::span<const float> next_values() const { return next_values_; }      // V(o_{n+1})
  std::span<const uint8_t> episode_ends() const { return episode_ends_; }  // terminated or truncated
  std::span<const int32_t> durations() const { return durations_; }        // m_n
  // Written by GAE (rl/gae.hpp), read by the update.
  std::span<float> advantages() { return advantages_; }
  std::span<float> returns() { return returns_; }
  std::span<const float> advantages() const { return advantages_; }
  std::span<const float> returns() const { return returns_; }

 private:
  void close_running(int env, float next_value);

  int num_envs_, horizon_, obs_dim_, action_dim_, slots_per_env_;
  double gamma_;
  bool with_guides_;
  int step_ = 0;  // steps taken in this rollout

  nn::Tensor<float> observations_;  // [slots, obs_dim]
  nn::Tensor<float> actions_;       // [slots, action_dim]
  nn::Tensor<float> guides_;        // [slots, action_dim] when with_guides_
  std::vector<uint8_t> columns_;    // [slots, action_dim] once columns were given
  std::vector<float> log_probs_, values_, reward_sums_, discounts_, next_values_;
  std::vector<float> advantages_, returns_;
  std::vector<uint8_t> episode_ends_;
  std::vector<int32_t> durations_;

  // Per env: completed decisions, whether one is running (at slot index closed_), and the
  // running decision's discount gamma^m, kept in double so long options do not drift.
  std::vector<int32_t> closed_;
  std::vector<uint8_t> running_;
  std::vector<double> running_discount_;

  std::vector<uint8_t> step_decision_mask_;  // [horizon, num_envs]
  std::vector<int32_t> completed_;
  int num_completed_ = 0;
};

}  // namespace mpyr::rl
