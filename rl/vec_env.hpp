// The batched environment PPO drives: one call steps every env by one control step, with
// automatic per-env reset. Temporally extended decisions (options, interface levels) stay inside
// the env; PPO sees only which envs take a new decision before each step.
#pragma once

#include <cstdint>
#include <span>

namespace mpyr::rl {

// Views into buffers owned by the env, valid until its next reset() or step().
struct VecEnvStep {
  std::span<const float> observations;  // [num_envs, obs_dim]; after an episode end, the new episode's first
  std::span<const float> rewards;       // [num_envs], of the step just taken (0 after reset)
  std::span<const uint8_t> terminated;  // [num_envs]: the episode ended in a terminal state
  std::span<const uint8_t> truncated;   // [num_envs]: the episode was cut (time limit), not terminal
  // [num_envs, obs_dim]: rows of envs whose episode just ended hold the last observation of that
  // episode (the state a truncated episode bootstraps from); other rows are unspecified.
  std::span<const float> final_observations;
  // [num_envs]: envs that take a new decision before the next step. Always set after reset and
  // after an episode end; otherwise set when the running decision has used up its duration.
  std::span<const uint8_t> decision_mask;
  // [num_envs, action_dim], or empty when the env has none: an action that imitates a reference
  // for the next decision (for tracking, the action whose PD targets are the reference pose),
  // which PPO can use for an auxiliary imitation loss (PpoConfig::imitation_coef).
  std::span<const float> guide_actions = {};
  // [num_envs, action_dim], or empty when every column of a new decision takes effect: for each
  // env about to decide, which columns of its decision the env will use (a residual interface
  // refreshes its coarser residuals only at their own boundaries). A learner scores a decision's
  // likelihood over those columns only.
  std::span<const uint8_t> decision_columns = {};
};

// One virtual call per batch step, never one per env.
class VecEnv {
 public:
  virtual ~VecEnv() = default;
  virtual int num_envs() const = 0;
  virtual int obs_dim() const = 0;
  virtual int action_dim() const = 0;
  // Starts every env on a new episode; the random streams are functions of (seed, env, episode).
  virtual VecEnvStep reset(uint64_t seed) = 0;
  // actions [num_envs, action_dim]: row e is read only where the last decision_mask[e] was set;
  // other envs continue their running decision.
  virtual VecEnvStep step(const float* actions) = 0;
};

}  // namespace mpyr::rl
