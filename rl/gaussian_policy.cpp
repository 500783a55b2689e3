// GaussianPolicy: construction, mean actions and its checkpoint tensors.
#include "rl/gaussian_policy.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "nn/state_io.hpp"

namespace mpyr::rl {
namespace {

nn::MlpConfig actor_config(int obs_dim, int action_dim, const std::vector<int>& hidden) {
  nn::MlpConfig config{{obs_dim}, nn::Activation::SiLU, nn::Activation::Identity};
  config.sizes.insert(config.sizes.end(), hidden.begin(), hidden.end());
  config.sizes.push_back(action_dim);
  return config;
}

std::vector<nn::MlpConfig> selector_config(int obs_dim, int gaussian_dim, int choices,
                                           const std::vector<int>& hidden) {
  if (choices < 2 || gaussian_dim % choices != 0)
    throw std::invalid_argument("GaussianPolicy: a selector needs >= 2 choices dividing the " +
                                std::to_string(gaussian_dim) + " Gaussian columns into blocks, got " +
                                std::to_string(choices));
  return {actor_config(obs_dim, choices, hidden)};
}

constexpr int kDefaultChunk = 1024;  // act_mean rows per actor call before reserve()

}  // namespace

GaussianPolicy::GaussianPolicy(nn::MlpConfig actor, std::vector<float> log_std, float obs_clip,
                               std::vector<nn::MlpConfig> selector)
    : actor_(std::move(actor)),
      log_std_(std::move(log_std)),
      normalizer_(actor_.input_size(), 1e-5, obs_clip) {
  for (nn::MlpConfig& config : selector) {
    choices_ = config.sizes.back();
    selector_.emplace_back(std::move(config));
  }
}

GaussianPolicy::GaussianPolicy(int obs_dim, int action_dim, const std::vector<int>& hidden,
                               double log_std, float obs_clip)
    : GaussianPolicy(
          actor_config(obs_dim, action_dim, hidden),
          std::vector<float>(static_cast<size_t>(action_dim), static_cast<float>(log_std)),
          obs_clip, {}) {}

GaussianPolicy::GaussianPolicy(int obs_dim, int gaussian_dim, const std::vector<int>& hidden,
                               double log_std, float obs_clip, int choices,
                               const std::vector<int>& selector_hidden)
    : GaussianPolicy(
          actor_config(obs_dim, gaussian_dim, hidden),
          std::vector<float>(static_cast<size_t>(gaussian_dim), static_cast<float>(log_std)),
          obs_clip, selector_config(obs_dim, gaussian_dim, choices, selector_hidden)) {}

void GaussianPolicy::init(uint64_t seed) {
  actor_.init(seed);
  for (nn::Mlp<float>& selector : selector_) selector.init(seed + 1);
}

void GaussianPolicy::set_matmul_precision(nn::MatmulPrecision precision) {
  actor_.set_matmul_precision(precision);
  for (nn::Mlp<float>& selector : selector_) selector.set_matmul_precision(precision);
}

GaussianPolicy GaussianPolicy::load(const nn::Checkpoint& checkpoint) {
  const nn::MlpConfig actor = nn::saved_mlp_config(checkpoint, "ppo.actor");
  float clip = 5.0f;
  if (checkpoint.contains("ppo.obs_clip")) {
    double value = 0.0;
    checkpoint.get("ppo.obs_clip", {1}, std::span<double>(&value, 1));
    clip = static_cast<float>(value);
  }
  std::vector<float> log_std;
  if (checkpoint.contains("ppo.log_std")) log_std.resize(static_cast<size_t>(actor.sizes.back()));
  std::vector<nn::MlpConfig> selector;
  if (checkpoint.contains("ppo.selector.w0")) {
    selector.push_back(nn::saved_mlp_config(checkpoint, "ppo.selector"));
    const int choices = selector.front().sizes.back();
    if (choices < 2 || actor.sizes.back() % choices != 0)
      throw nn::CheckpointError(checkpoint.source() + ": tensor ppo.selector: " +
                                std::to_string(choices) + " choices do not divide the actor's " +
                                std::to_string(actor.sizes.back()) + " outputs into blocks");
  }
  GaussianPolicy policy(actor, std::move(log_std), clip, std::move(selector));
  policy.load_into(checkpoint);
  return policy;
}

void GaussianPolicy::reserve(int max_batch) {
  actor_.reserve(max_batch);
  for (nn::Mlp<float>& selector : selector_) selector.reserve(max_batch);
  if (max_batch > capacity_) {
    normalized_ = nn::Tensor<float>(max_batch, obs_dim());
    capacity_ = max_batch;
  }
}

void GaussianPolicy::act_mean(const float* raw_observations, int batch, float* actions) {
  if (capacity_ == 0) reserve(std::min(batch, kDefaultChunk));
  const int obs = obs_dim(), act = action_dim(), gaussian = gaussian_dim();
  for (int done = 0; done < batch;) {
    const int count = std::min(capacity_, batch - done);
    normalizer_.normalize(raw_observations + static_cast<size_t>(done) * obs, normalized_.data(),
                          count);
    const float* mean = actor_.infer(normalized_.data(), count);
    float* out = actions + static_cast<size_t>(done) * act;
    for (int i = 0; i < count; ++i)
      std::copy(mean + static_cast<size_t>(i) * gaussian, mean + static_cast<size_t>(i + 1) * gaussian,
                out + static_cast<size_t>(i) * act);
    if (has_selector()) {
      const float* logits = selector_.front().infer(normalized_.data(), count);
      for (int i = 0; i < count; ++i) {
        const float* row = logits + static_cast<size_t>(i) * choices_;
        out[static_cast<size_t>(i) * act + gaussian] =
            static_cast<float>(std::max_element(row, row + choices_) - row);
      }
    }
    done += count;
  }
}

void GaussianPolicy::save(nn::Checkpoint& checkpoint) const {
  nn::save_mlp(checkpoint, "ppo.actor", actor_);
  for (const nn::Mlp<float>& selector : selector_) nn::save_mlp(checkpoint, "ppo.selector", selector);
  nn::save_normalizer(checkpoint, "ppo.obs_norm", normalizer_);
  if (!log_std_.empty())
    checkpoint.put("ppo.log_std", {static_cast<int64_t>(log_std_.size())},
                   std::span<const float>(log_std_));
  const double clip = normalizer_.clip();
  checkpoint.put("ppo.obs_clip", {1}, std::span<const double>(&clip, 1));
}

void GaussianPolicy::load_into(const nn::Checkpoint& checkpoint) {
  nn::load_mlp(checkpoint, "ppo.actor", actor_);
  if (has_selector() != checkpoint.contains("ppo.selector.w0"))
    throw nn::CheckpointError(checkpoint.source() + ": tensor ppo.selector: " +
                              (has_selector() ? "missing (the policy has an interface selector)"
                                              : "present (the policy has no interface selector)"));
  for (nn::Mlp<float>& selector : selector_) nn::load_mlp(checkpoint, "ppo.selector", selector);
  nn::load_normalizer(checkpoint, "ppo.obs_norm", normalizer_);
  if (!log_std_.empty() && checkpoint.contains("ppo.log_std"))
    checkpoint.get("ppo.log_std", {static_cast<int64_t>(log_std_.size())},
                   std::span<float>(log_std_));
}

}  // namespace mpyr::rl
