// Deterministic first-episode evaluation of a task policy.
#include "rl/task_evaluator.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace mpyr::rl {

TaskEvaluation evaluate_task(HumanoidEnv& env, GaussianPolicy& policy, uint64_t seed,
                             int max_steps) {
  const int n = env.num_envs(), obs_dim = env.obs_dim(), action_dim = env.action_dim();
  if (max_steps <= 0) max_steps = env.config().max_episode_steps;
  policy.reserve(n);
  std::vector<float> actions(static_cast<size_t>(n) * action_dim, 0.0f), rows, row_actions;
  std::vector<double> returns(static_cast<size_t>(n), 0.0);
  std::vector<int> lengths(static_cast<size_t>(n), 0), deciding;
  std::vector<int64_t> decisions(static_cast<size_t>(n), 0), dimensions(static_cast<size_t>(n), 0);
  std::vector<uint8_t> done(static_cast<size_t>(n), 0), fell(static_cast<size_t>(n), 0);
  TaskEvaluation result;
  const double control_hz = 1.0 / env.config().control_dt();
  if (policy.has_selector()) result.choice_counts.assign(static_cast<size_t>(policy.choices()), 0);
  VecEnvStep step = env.reset(seed);
  int remaining = n;
  for (int t = 0; t < max_steps && remaining > 0; ++t) {
    deciding.clear();
    for (int e = 0; e < n; ++e)
      if (step.decision_mask[static_cast<size_t>(e)] && !done[static_cast<size_t>(e)])
        deciding.push_back(e);
    const int k = static_cast<int>(deciding.size());
    if (k > 0) {
      rows.resize(static_cast<size_t>(k) * obs_dim);
      row_actions.resize(static_cast<size_t>(k) * action_dim);
      for (int i = 0; i < k; ++i)
        std::copy_n(step.observations.data() + static_cast<size_t>(deciding[i]) * obs_dim, obs_dim,
                    rows.data() + static_cast<size_t>(i) * obs_dim);
      policy.act_mean(rows.data(), k, row_actions.data());
      for (int i = 0; i < k; ++i)
        std::copy_n(row_actions.data() + static_cast<size_t>(i) * action_dim, action_dim,
                    actions.data() + static_cast<size_t>(deciding[i]) * action_dim);
      result.decisions += k;
      for (int i = 0; i < k; ++i) {
        const size_t e = static_cast<size_t>(deciding[i]);
        decisions[e] += 1;
        int64_t in_effect = policy.gaussian_dim();
        if (policy.has_selector()) {
          const int choice = static_cast<int>(row_actions[static_cast<size_t>(i) * action_dim + policy.gaussian_dim()]);
          result.choice_counts[static_cast<size_t>(choice)] += 1;
          in_effect = policy.block_dim();
        } else if (!step.decision_columns.empty()) {
          in_effect = std::count(step.decision_columns.begin() + static_cast<std::ptrdiff_t>(e * action_dim),
                                 step.decision_columns.begin() + static_cast<std::ptrdiff_t>((e + 1) * action_dim), 1);
        }
        dimensions[e] += in_effect;
      }
    }
    step = env.step(actions.data());
    for (int e = 0; e < n; ++e) {
      const size_t i = static_cast<size_t>(e);
      if (done[i]) continue;
      returns[i] += step.rewards[i];
      lengths[i] += 1;
      if (step.terminated[i] || step.truncated[i]) {
        done[i] = 1;
        fell[i] = step.terminated[i];
        remaining -= 1;
      }
    }
  }
  for (int e = 0; e < n; ++e) {
    const size_t i = static_cast<size_t>(e);
    result.episodes += 1;
    result.mean_return += returns[i] / n;
    result.mean_step_reward += (lengths[i] ? returns[i] / lengths[i] : 0.0) / n;
    result.mean_length += static_cast<double>(lengths[i]) / n;
    result.terminated += fell[i];
    if (lengths[i] > 0) {
      result.mean_decision_hz += control_hz * static_cast<double>(decisions[i]) / lengths[i] / n;
      result.mean_latent_bandwidth += static_cast<double>(dimensions[i]) / lengths[i] / n;
    }
  }
  return result;
}

std::string task_evaluation_json(const TaskEvaluation& evaluation) {
  char text[384];
  std::snprintf(text, sizeof(text),
                "{\"episodes\": %d, \"mean_return\": %.4f, \"mean_step_reward\": %.5f, "
                "\"mean_length\": %.2f, \"terminated\": %d, \"decisions\": %lld, "
                "\"decision_hz\": %.4f, \"latent_bandwidth\": %.4f",
                evaluation.episodes, evaluation.mean_return, evaluation.mean_step_reward,
                evaluation.mean_length, evaluation.terminated,
                static_cast<long long>(evaluation.decisions), evaluation.mean_decision_hz,
                evaluation.mean_latent_bandwidth);
  std::string json = text;
  if (!evaluation.choice_counts.empty()) {
    json += ", \"choices\": [";
    for (size_t k = 0; k < evaluation.choice_counts.size(); ++k)
      json += (k ? ", " : "") + std::to_string(evaluation.choice_counts[k]);
    json += "]";
  }
  return json + "}";
}

}  // namespace mpyr::rl
