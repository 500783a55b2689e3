// Evaluation of a downstream task policy: every env of `env` runs one episode from a reset with
// the policy's mean action (deterministic), taken where the env asks for a decision (the action
// interface holds it otherwise); the figures are over those first episodes. The env's task holds
// its own seed, so an evaluator env built with a fixed seed scores every checkpoint on the same
// episode starts and goals.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rl/gaussian_policy.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::rl {

struct TaskEvaluation {
  int episodes = 0;
  double mean_return = 0.0;       // undiscounted sum of the episode's rewards
  double mean_step_reward = 0.0;  // return / length, averaged over episodes
  double mean_length = 0.0;       // control steps
  int terminated = 0;             // episodes that ended by a fall (or the task's own end)
  int64_t decisions = 0;          // policy decisions taken over all episodes
  // Decision bandwidth (paper appendix "Decision Bandwidth"), means over episodes: f_dec =
  // f_control N / length in Hz and B = (sum of the decisions' dimensions in effect) / length
  // per control step (the columns in effect: a selector's block, a cascade's refreshed levels).
  double mean_decision_hz = 0.0;
  double mean_latent_bandwidth = 0.0;
  std::vector<int64_t> choice_counts;  // decisions per selector choice (policies with a selector)
};

// Runs at most max_steps control steps (the env's episode cap by default).
TaskEvaluation evaluate_task(HumanoidEnv& env, GaussianPolicy& policy, uint64_t seed,
                             int max_steps = 0);

// {"episodes": ..., "mean_return": ..., ...}
std::string task_evaluation_json(const TaskEvaluation& evaluation);

}  // namespace mpyr::rl
