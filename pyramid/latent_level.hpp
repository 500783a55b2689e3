// One pyramid level's networks: encoder q_l(z | s^p, goal) and prior p_l(z | s^p), each an MLP
// to [mean (latent_dim), log-variance (latent_dim)], and decoder D_l(z, s^p[, phase]), with the
// running normaliser of the observation they read (s^p and the goal columns). Saved under a
// prefix as self-describing tensors (spec, layer sizes, activations); loaded frozen it is only
// run forward (encoder mean, prior sample, decode) and holds no optimiser state.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "nn/checkpoint.hpp"
#include "nn/gemm_bf16.hpp"
#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"
#include "nn/rank_reduce.hpp"
#include "nn/tensor.hpp"
#include "pyramid/level_spec.hpp"

namespace mpyr::pyramid {

class LatentLevel {
 public:
  LatentLevel(LevelSpec spec, const LevelSizes& sizes, float obs_clip = 5.0f);
  // A level saved by save() under prefix, its shape from the checkpoint.
  static LatentLevel load(const nn::Checkpoint& checkpoint, const std::string& prefix);

  // Parameters from counter-based streams keyed by (seed, level, network).
  void init(uint64_t seed);
  void set_matmul_precision(nn::MatmulPrecision precision);
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const;
  void load_into(const nn::Checkpoint& checkpoint, const std::string& prefix);

  const LevelSpec& spec() const { return spec_; }
  nn::Mlp<float>& encoder() { return encoder_; }
  nn::Mlp<float>& prior() { return prior_; }
  nn::Mlp<float>& decoder() { return decoder_; }
  const nn::Mlp<float>& encoder() const { return encoder_; }
  const nn::Mlp<float>& prior() const { return prior_; }
  const nn::Mlp<float>& decoder() const { return decoder_; }
  // Statistics of the encoder's input [proprio_dim + goal_dim]; the prior and decoder read its
  // first proprio_dim columns, normalised by proprio_normalizer() (the same statistics).
  const nn::RunningNormalizer& normalizer() const { return normalizer_; }
  const nn::RunningNormalizer& proprio_normalizer() const { return proprio_normalizer_; }
  // Adds raw encoder-input rows [count, proprio_dim + goal_dim] to the statistics; with
  // `reducer`, every rank's rows (a collective: every rank calls it; nn/rank_reduce.hpp), and
  // returns every rank's count.
  void update_statistics(const float* rows, int count);
  std::span<const int64_t> update_statistics(const float* rows, int count, nn::RankReducer& reducer);
  int64_t parameter_count() const;

 private:
  LatentLevel(LevelSpec spec, nn::MlpConfig encoder, nn::MlpConfig prior, nn::MlpConfig decoder,
              float obs_clip);

  LevelSpec spec_;
  nn::Mlp<float> encoder_, prior_, decoder_;
  void refresh_proprio_normalizer();

  nn::RunningNormalizer normalizer_;
  nn::RunningNormalizer proprio_normalizer_;
};

// Width of one reference observation in a goal (humanoid::kReferenceObservationSize).
inline constexpr int kReferenceColumns = 576;

// Clamps head log-variances into the spec's range and converts them to log-std (0.5 lv):
// heads [rows, 2 * latent] -> mean [rows, latent] and log_std [rows, latent].
void split_gaussian_head(const LevelSpec& spec, const float* heads, int rows, float* mean,
                         float* log_std);

// The fixed and residual interfaces' top latent: for each env e of envs, z[e] = the mean of the
// level's prior on env e's raw proprioception (row e of proprio) + dz[e], the latent_dim numbers
// at residuals + e * residual_stride; z is [num_envs, latent_dim]. inputs is a scratch of at
// least envs.size() rows of proprio_dim.
void prior_mean_plus_residual(LatentLevel& level, std::span<const int> envs,
                              const nn::Tensor<float>& proprio, const float* residuals,
                              int residual_stride, nn::Tensor<float>& inputs, float* z);
// Backward of split_gaussian_head: d_heads [rows, 2 * latent] from d_mean and d_log_std (zero
// where the clamp was active).
void split_gaussian_head_backward(const LevelSpec& spec, const float* heads, int rows,
                                  const float* d_mean, const float* d_log_std, float* d_heads);

}  // namespace mpyr::pyramid
