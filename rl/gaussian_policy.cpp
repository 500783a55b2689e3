// GaussianPolicy: construction, mean actions and its checkpoint tensors.
#include "rl/gaussian_policy.hpp"

#include <algorithm>

#include "nn/state_io.hpp"

namespace mpyr::rl {
namespace {

nn::MlpConfig actor_config(int obs_dim, int action_dim, const std::vector<int>& hidden) {
  nn::MlpConfig config{{obs_dim}, nn::Activation::SiLU, nn::Activation::Identity};
  config.sizes.insert(config.sizes.end(), hidden.begin(), hidden.end());
  config.sizes.push_back(action_dim);
  return config;
}

constexpr int kDefaultChunk = 1024;  // act_mean rows per actor call before reserve()

}  // namespace

GaussianPolicy::GaussianPolicy(nn::MlpConfig actor, std::vector<float> log_std, float obs_clip)
    : actor_(std::move(actor)),
      log_std_(std::move(log_std)),
      normalizer_(actor_.input_size(), 1e-5, obs_clip) {}

GaussianPolicy::GaussianPolicy(int obs_dim, int action_dim, const std::vector<int>& hidden,
                               double log_std, float obs_clip)
    : GaussianPolicy(
          actor_config(obs_dim, action_dim, hidden),
          std::vector<float>(static_cast<size_t>(action_dim), static_cast<float>(log_std)),
          obs_clip) {}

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
  GaussianPolicy policy(actor, std::move(log_std), clip);
  policy.load_into(checkpoint);
  return policy;
}

void GaussianPolicy::reserve(int max_batch) {
  actor_.reserve(max_batch);
  if (max_batch > capacity_) {
    normalized_ = nn::Tensor<float>(max_batch, obs_dim());
    capacity_ = max_batch;
  }
}

void GaussianPolicy::act_mean(const float* raw_observations, int batch, float* actions) {
  if (capacity_ == 0) reserve(std::min(batch, kDefaultChunk));
  const int obs = obs_dim(), act = action_dim();
  for (int done = 0; done < batch;) {
    const int count = std::min(capacity_, batch - done);
    normalizer_.normalize(raw_observations + static_cast<size_t>(done) * obs, normalized_.data(),
                          count);
    const float* mean = actor_.infer(normalized_.data(), count);
    std::copy(mean, mean + static_cast<size_t>(count) * act,
              actions + static_cast<size_t>(done) * act);
    done += count;
  }
}

void GaussianPolicy::save(nn::Checkpoint& checkpoint) const {
  nn::save_mlp(checkpoint, "ppo.actor", actor_);
  nn::save_normalizer(checkpoint, "ppo.obs_norm", normalizer_);
  if (!log_std_.empty())
    checkpoint.put("ppo.log_std", {static_cast<int64_t>(log_std_.size())},
                   std::span<const float>(log_std_));
  const double clip = normalizer_.clip();
  checkpoint.put("ppo.obs_clip", {1}, std::span<const double>(&clip, 1));
}

void GaussianPolicy::load_into(const nn::Checkpoint& checkpoint) {
  nn::load_mlp(checkpoint, "ppo.actor", actor_);
  nn::load_normalizer(checkpoint, "ppo.obs_norm", normalizer_);
  if (!log_std_.empty() && checkpoint.contains("ppo.log_std"))
    checkpoint.get("ppo.log_std", {static_cast<int64_t>(log_std_.size())},
                   std::span<float>(log_std_));
}

}  // namespace mpyr::rl
