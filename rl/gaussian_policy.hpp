// GaussianPolicy: what acting needs and nothing a learner keeps: the actor MLP (normalised
// observation -> Gaussian mean), its fixed state-independent log-std and the running observation
// normaliser. PPO holds one with its critic, optimisers and storage; evaluation, export and the
// pyramid's teacher labelling load only this. A saved policy describes itself (layer sizes,
// activations, log-std, observation size), so loading needs no config file.
// With a selector (Mixture of Interfaces) the policy also holds a categorical selector MLP over K
// choices on the same normalised observation; its action rows are then [the Gaussian part |
// choice g as a number 0 .. K-1], the Gaussian part being K blocks of equal width of which only
// block g takes effect (the residual for the chosen interface).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"
#include "nn/gemm_bf16.hpp"
#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"
#include "nn/tensor.hpp"

namespace mpyr::rl {

class GaussianPolicy {
 public:
  // actor: sizes obs_dim, hidden..., action_dim with SiLU hidden layers and an identity output.
  GaussianPolicy(int obs_dim, int action_dim, const std::vector<int>& hidden, double log_std,
                 float obs_clip);
  // A policy with a selector over `choices` options: action_dim is the Gaussian part's width (a
  // multiple of choices); rows are one column wider.
  GaussianPolicy(int obs_dim, int gaussian_dim, const std::vector<int>& hidden, double log_std,
                 float obs_clip, int choices, const std::vector<int>& selector_hidden);
  // A policy as saved by save() (or a PPO learner checkpoint, which contains one), its shape
  // taken from the checkpoint. Policies saved before the log-std was recorded load without one
  // (has_log_std() false): act_mean works, a learner cannot sample from it.
  static GaussianPolicy load(const nn::Checkpoint& checkpoint);

  // The selector, when there is one, from a stream of its own (seed + 1).
  void init(uint64_t seed);
  void set_matmul_precision(nn::MatmulPrecision precision);
  // Sizes the actor's workspace for batches up to max_batch.
  void reserve(int max_batch);

  // The mean action of raw observations [batch, obs_dim] into actions [batch, action_dim]
  // (statistics not updated); any batch size, in chunks of the reserved size. With a selector,
  // the choice column holds the most probable choice (the lowest index on ties).
  void act_mean(const float* raw_observations, int batch, float* actions);

  // Tensors ppo.actor.*, ppo.obs_norm.*, ppo.log_std (names kept from the first teacher files).
  void save(nn::Checkpoint& checkpoint) const;
  // Into this policy; throws nn::CheckpointError naming the tensor on another shape.
  void load_into(const nn::Checkpoint& checkpoint);

  int obs_dim() const { return actor_.input_size(); }
  // Width of an action row: the Gaussian part, plus the choice column with a selector.
  int action_dim() const { return gaussian_dim() + (has_selector() ? 1 : 0); }
  int gaussian_dim() const { return actor_.output_size(); }
  bool has_selector() const { return choices_ > 0; }
  int choices() const { return choices_; }
  // Width of one choice's block of the Gaussian part (the whole part without a selector).
  int block_dim() const { return has_selector() ? gaussian_dim() / choices_ : gaussian_dim(); }
  nn::Mlp<float>& selector() { return selector_.front(); }
  bool has_log_std() const { return !log_std_.empty(); }
  const std::vector<float>& log_std() const { return log_std_; }
  nn::Mlp<float>& actor() { return actor_; }
  const nn::Mlp<float>& actor() const { return actor_; }
  nn::RunningNormalizer& normalizer() { return normalizer_; }
  const nn::RunningNormalizer& normalizer() const { return normalizer_; }

 private:
  GaussianPolicy(nn::MlpConfig actor, std::vector<float> log_std, float obs_clip,
                 std::vector<nn::MlpConfig> selector);

  nn::Mlp<float> actor_;
  std::vector<nn::Mlp<float>> selector_;  // none, or the one selector (logits over choices_)
  int choices_ = 0;
  std::vector<float> log_std_;  // [action_dim]; empty when a loaded file recorded none
  nn::RunningNormalizer normalizer_;
  nn::Tensor<float> normalized_;  // act_mean's workspace
  int capacity_ = 0;
};

}  // namespace mpyr::rl
