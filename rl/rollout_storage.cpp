// Rollout storage of semi-Markov transitions: accumulation of r̄_n and γ̄_n per running decision,
// closing at decision boundaries and episode ends, and carry-over of running decisions.
#include "rl/rollout_storage.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace mpyr::rl {

RolloutStorage::RolloutStorage(int num_envs, int horizon, int obs_dim, int action_dim, double gamma,
                               bool with_guides)
    : num_envs_(num_envs),
      horizon_(horizon),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      // One decision can start per step, plus the one carried in from the previous rollout.
      slots_per_env_(horizon + 1),
      gamma_(gamma),
      with_guides_(with_guides) {
  if (num_envs <= 0 || horizon <= 0 || obs_dim <= 0 || action_dim <= 0)
    throw std::invalid_argument("RolloutStorage: num_envs, horizon, obs_dim and action_dim must be > 0");
  const size_t slots = static_cast<size_t>(num_envs) * static_cast<size_t>(slots_per_env_);
  observations_ = nn::Tensor<float>(static_cast<int64_t>(slots), obs_dim);
  actions_ = nn::Tensor<float>(static_cast<int64_t>(slots), action_dim);
  if (with_guides_) guides_ = nn::Tensor<float>(static_cast<int64_t>(slots), action_dim);
  for (auto* field : {&log_probs_, &values_, &reward_sums_, &discounts_, &next_values_, &advantages_,
                      &returns_})
    field->assign(slots, 0.0f);
  episode_ends_.assign(slots, 0);
  durations_.assign(slots, 0);
  closed_.assign(static_cast<size_t>(num_envs), 0);
  running_.assign(static_cast<size_t>(num_envs), 0);
  running_discount_.assign(static_cast<size_t>(num_envs), 1.0);
  step_decision_mask_.assign(static_cast<size_t>(horizon) * num_envs, 0);
  completed_.assign(slots, 0);
}

void RolloutStorage::begin_rollout() {
  for (int env = 0; env < num_envs_; ++env) {
    const size_t e = static_cast<size_t>(env);
    if (running_[e] && closed_[e] > 0) {
      const int from = slot(env, closed_[e]);
      const int to = slot(env, 0);
      std::memcpy(observations_.row(to), observations_.row(from), sizeof(float) * obs_dim_);
      std::memcpy(actions_.row(to), actions_.row(from), sizeof(float) * action_dim_);
      if (with_guides_) std::memcpy(guides_.row(to), guides_.row(from), sizeof(float) * action_dim_);
      if (!columns_.empty())
        std::memcpy(columns_.data() + static_cast<size_t>(to) * action_dim_,
                    columns_.data() + static_cast<size_t>(from) * action_dim_, action_dim_);
      const size_t f = static_cast<size_t>(from), t = static_cast<size_t>(to);
      log_probs_[t] = log_probs_[f];
      values_[t] = values_[f];
      reward_sums_[t] = reward_sums_[f];
      discounts_[t] = discounts_[f];
      durations_[t] = durations_[f];
      episode_ends_[t] = 0;
    }
    closed_[e] = 0;
  }
  std::fill(step_decision_mask_.begin(), step_decision_mask_.end(), uint8_t{0});
  num_completed_ = 0;
  step_ = 0;
}

void RolloutStorage::close_running(int env, float next_value) {
  const size_t s = static_cast<size_t>(slot(env, closed_[static_cast<size_t>(env)]));
  next_values_[s] = next_value;
  ++closed_[static_cast<size_t>(env)];
  running_[static_cast<size_t>(env)] = 0;
}

void RolloutStorage::begin_decisions(const uint8_t* decision_mask, const float* obs,
                                     const float* actions, const float* log_probs,
                                     const float* values, const float* guides,
                                     const uint8_t* columns) {
  if (step_ >= horizon_) throw std::logic_error("RolloutStorage: more steps than the horizon");
  if (columns && columns_.empty())
    columns_.assign(static_cast<size_t>(num_envs_) * slots_per_env_ * action_dim_, 1);
  if (with_guides_ && !guides) throw std::invalid_argument("RolloutStorage: built with guides but given none");
  for (int env = 0; env < num_envs_; ++env) {
    if (!decision_mask[env]) continue;
    const size_t e = static_cast<size_t>(env);
    // The successor's value is V(o_{t_{n+1}}) for the decision it ends.
    if (running_[e]) close_running(env, values[env]);
    const int s = slot(env, closed_[e]);
    const size_t si = static_cast<size_t>(s);
    std::memcpy(observations_.row(s), obs + static_cast<size_t>(env) * obs_dim_, sizeof(float) * obs_dim_);
    std::memcpy(actions_.row(s), actions + static_cast<size_t>(env) * action_dim_,
                sizeof(float) * action_dim_);
    if (with_guides_)
      std::memcpy(guides_.row(s), guides + static_cast<size_t>(env) * action_dim_, sizeof(float) * action_dim_);
    if (!columns_.empty()) {
      uint8_t* row = columns_.data() + si * action_dim_;
      if (columns)
        std::memcpy(row, columns + static_cast<size_t>(env) * action_dim_, action_dim_);
      else
        std::fill(row, row + action_dim_, uint8_t{1});
    }
    log_probs_[si] = log_probs[env];
    values_[si] = values[env];
    reward_sums_[si] = 0.0f;
    discounts_[si] = 1.0f;
    durations_[si] = 0;
    episode_ends_[si] = 0;
    running_[e] = 1;
    running_discount_[e] = 1.0;
    step_decision_mask_[static_cast<size_t>(step_) * num_envs_ + e] = 1;
  }
}

void RolloutStorage::add_step(const float* rewards, const uint8_t* terminated, const uint8_t* truncated,
                              const float* truncation_values) {
  for (int env = 0; env < num_envs_; ++env) {
    const size_t e = static_cast<size_t>(env);
    if (!running_[e])
      throw std::logic_error("RolloutStorage: env " + std::to_string(env) + " stepped at step " +
                             std::to_string(step_) + " without a running decision");
    const size_t s = static_cast<size_t>(slot(env, closed_[e]));
    // r̄_n = sum_i gamma^i r_{t_n+i}: the running discount is gamma^i before this step.
    reward_sums_[s] += static_cast<float>(running_discount_[e] * rewards[env]);
    running_discount_[e] *= gamma_;
    ++durations_[s];
    discounts_[s] = static_cast<float>(running_discount_[e]);
    if (terminated[env]) {
      discounts_[s] = 0.0f;
      episode_ends_[s] = 1;
      close_running(env, 0.0f);
    } else if (truncated[env]) {
      episode_ends_[s] = 1;
      close_running(env, truncation_values[env]);
    }
  }
  ++step_;
}

void RolloutStorage::end_rollout(const uint8_t* next_decision_mask, const float* next_values) {
  for (int env = 0; env < num_envs_; ++env) {
    if (running_[static_cast<size_t>(env)] && next_decision_mask[env]) close_running(env, next_values[env]);
  }
  num_completed_ = 0;
  for (int env = 0; env < num_envs_; ++env) {
    for (int n = 0; n < closed_[static_cast<size_t>(env)]; ++n) completed_[static_cast<size_t>(num_completed_++)] = slot(env, n);
  }
}

void RolloutStorage::save_carried(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  const int64_t n = num_envs_;
  std::vector<double> running(static_cast<size_t>(n)), running_discount(running_discount_), log_prob(running.size()),
      value(running.size()), reward_sum(running.size()), discount(running.size()), duration(running.size());
  nn::Tensor<float> obs(n, obs_dim_), action(n, action_dim_), guide(with_guides_ ? n : 1, action_dim_);
  std::vector<double> columns(columns_.empty() ? 0 : static_cast<size_t>(n) * action_dim_, 1.0);
  obs.fill(0.0f);
  action.fill(0.0f);
  guide.fill(0.0f);
  for (int env = 0; env < num_envs_; ++env) {
    const size_t e = static_cast<size_t>(env);
    if (!running_[e]) continue;
    const int s = slot(env, closed_[e]);
    const size_t si = static_cast<size_t>(s);
    running[e] = 1.0;
    std::memcpy(obs.row(env), observations_.row(s), sizeof(float) * obs_dim_);
    std::memcpy(action.row(env), actions_.row(s), sizeof(float) * action_dim_);
    if (with_guides_) std::memcpy(guide.row(env), guides_.row(s), sizeof(float) * action_dim_);
    for (size_t j = 0; j < columns.size() / static_cast<size_t>(n); ++j)
      columns[e * action_dim_ + j] = columns_[si * action_dim_ + j];
    log_prob[e] = log_probs_[si];
    value[e] = values_[si];
    reward_sum[e] = reward_sums_[si];
    discount[e] = discounts_[si];
    duration[e] = durations_[si];
  }
  const auto put = [&](const char* name, const std::vector<double>& v) {
    checkpoint.put(prefix + "." + name, {n}, std::span<const double>(v));
  };
  put("running", running);
  put("running_discount", running_discount);
  put("log_prob", log_prob);
  put("value", value);
  put("reward_sum", reward_sum);
  put("discount", discount);
  put("duration", duration);
  checkpoint.put(prefix + ".obs", {n, obs_dim_}, std::span<const float>(obs.data(), static_cast<size_t>(obs.size())));
  checkpoint.put(prefix + ".action", {n, action_dim_},
                 std::span<const float>(action.data(), static_cast<size_t>(action.size())));
  if (with_guides_)
    checkpoint.put(prefix + ".guide", {n, action_dim_},
                   std::span<const float>(guide.data(), static_cast<size_t>(guide.size())));
  if (!columns.empty()) checkpoint.put(prefix + ".columns", {n, action_dim_}, std::span<const double>(columns));
}

void RolloutStorage::load_carried(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  const int64_t n = num_envs_;
  std::vector<double> running(static_cast<size_t>(n)), running_discount(running.size()), log_prob(running.size()),
      value(running.size()), reward_sum(running.size()), discount(running.size()), duration(running.size());
  const auto get = [&](const char* name, std::vector<double>& v) {
    checkpoint.get(prefix + "." + name, {n}, std::span<double>(v));
  };
  get("running", running);
  get("running_discount", running_discount);
  get("log_prob", log_prob);
  get("value", value);
  get("reward_sum", reward_sum);
  get("discount", discount);
  get("duration", duration);
  nn::Tensor<float> obs(n, obs_dim_), action(n, action_dim_), guide(with_guides_ ? n : 1, action_dim_);
  checkpoint.get(prefix + ".obs", {n, obs_dim_}, std::span<float>(obs.data(), static_cast<size_t>(obs.size())));
  checkpoint.get(prefix + ".action", {n, action_dim_}, std::span<float>(action.data(), static_cast<size_t>(action.size())));
  if (with_guides_)
    checkpoint.get(prefix + ".guide", {n, action_dim_}, std::span<float>(guide.data(), static_cast<size_t>(guide.size())));
  std::vector<double> columns;
  if (checkpoint.contains(prefix + ".columns")) {
    columns.resize(static_cast<size_t>(n) * action_dim_);
    checkpoint.get(prefix + ".columns", {n, action_dim_}, std::span<double>(columns));
    if (columns_.empty()) columns_.assign(static_cast<size_t>(num_envs_) * slots_per_env_ * action_dim_, 1);
  }
  for (int env = 0; env < num_envs_; ++env) {
    const size_t e = static_cast<size_t>(env);
    closed_[e] = 0;
    running_[e] = running[e] != 0.0;
    running_discount_[e] = running_discount[e];
    if (!running_[e]) continue;
    const int s = slot(env, 0);
    const size_t si = static_cast<size_t>(s);
    std::memcpy(observations_.row(s), obs.row(env), sizeof(float) * obs_dim_);
    std::memcpy(actions_.row(s), action.row(env), sizeof(float) * action_dim_);
    if (with_guides_) std::memcpy(guides_.row(s), guide.row(env), sizeof(float) * action_dim_);
    for (size_t j = 0; j < columns.size() / static_cast<size_t>(n); ++j)
      columns_[si * action_dim_ + j] = static_cast<uint8_t>(columns[e * action_dim_ + j]);
    log_probs_[si] = static_cast<float>(log_prob[e]);
    values_[si] = static_cast<float>(value[e]);
    reward_sums_[si] = static_cast<float>(reward_sum[e]);
    discounts_[si] = static_cast<float>(discount[e]);
    durations_[si] = static_cast<int32_t>(duration[e]);
    episode_ends_[si] = 0;
  }
  num_completed_ = 0;
  step_ = 0;
}

}  // namespace mpyr::rl
