// LatentLevel: networks, initialisation, checkpoint tensors and the Gaussian head split.
#include "pyramid/latent_level.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "nn/random.hpp"
#include "nn/state_io.hpp"

namespace mpyr::pyramid {
namespace {

nn::MlpConfig mlp(int input, const std::vector<int>& hidden, int output) {
  nn::MlpConfig config{{input}, nn::Activation::SiLU, nn::Activation::Identity};
  config.sizes.insert(config.sizes.end(), hidden.begin(), hidden.end());
  config.sizes.push_back(output);
  return config;
}

constexpr int kSpecFields = 9;

std::vector<double> spec_values(const LevelSpec& s) {
  return {static_cast<double>(s.level),
          static_cast<double>(s.horizon),
          static_cast<double>(s.phases),
          static_cast<double>(s.latent_dim),
          static_cast<double>(s.output_dim),
          static_cast<double>(s.proprio_dim),
          static_cast<double>(s.goal_dim),
          s.logvar_min,
          s.logvar_max};
}

LevelSpec spec_from(const std::vector<double>& v) {
  LevelSpec s;
  s.level = static_cast<int>(v[0]);
  s.horizon = static_cast<int>(v[1]);
  s.phases = static_cast<int>(v[2]);
  s.latent_dim = static_cast<int>(v[3]);
  s.output_dim = static_cast<int>(v[4]);
  s.proprio_dim = static_cast<int>(v[5]);
  s.goal_dim = static_cast<int>(v[6]);
  s.logvar_min = v[7];
  s.logvar_max = v[8];
  return s;
}

void check_network(const nn::Checkpoint& checkpoint, const std::string& name,
                   const nn::MlpConfig& config, int input, int output) {
  if (config.sizes.front() != input || config.sizes.back() != output)
    throw nn::CheckpointError(checkpoint.source() + ": " + name + " maps " +
                              std::to_string(config.sizes.front()) + " -> " +
                              std::to_string(config.sizes.back()) + ", its level spec needs " +
                              std::to_string(input) + " -> " + std::to_string(output));
}

}  // namespace

LatentLevel::LatentLevel(LevelSpec spec, nn::MlpConfig encoder, nn::MlpConfig prior,
                         nn::MlpConfig decoder, float obs_clip)
    : spec_(spec),
      encoder_(std::move(encoder)),
      prior_(std::move(prior)),
      decoder_(std::move(decoder)),
      normalizer_(spec.encoder_input(), 1e-5, obs_clip),
      proprio_normalizer_(spec.proprio_dim, 1e-5, obs_clip) {
  if (spec_.goal_dim != static_cast<int>(spec_.goal_offsets.size()) * kReferenceColumns)
    throw std::invalid_argument("LatentLevel: level " + std::to_string(spec_.level) + " goal of " +
                                std::to_string(spec_.goal_dim) + " columns for " +
                                std::to_string(spec_.goal_offsets.size()) +
                                " reference frames of " + std::to_string(kReferenceColumns));
}

LatentLevel::LatentLevel(LevelSpec spec, const LevelSizes& sizes, float obs_clip)
    : LatentLevel(spec, mlp(spec.encoder_input(), sizes.encoder, 2 * spec.latent_dim),
                  mlp(spec.prior_input(), sizes.prior, 2 * spec.latent_dim),
                  mlp(spec.decoder_input(), sizes.decoder, spec.output_dim), obs_clip) {}

LatentLevel LatentLevel::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  std::vector<double> values(kSpecFields);
  checkpoint.get(prefix + ".spec", {kSpecFields}, std::span<double>(values));
  LevelSpec spec = spec_from(values);
  const nn::MlpConfig encoder = nn::saved_mlp_config(checkpoint, prefix + ".encoder");
  const nn::MlpConfig prior = nn::saved_mlp_config(checkpoint, prefix + ".prior");
  const nn::MlpConfig decoder = nn::saved_mlp_config(checkpoint, prefix + ".decoder");
  check_network(checkpoint, prefix + ".encoder", encoder, spec.encoder_input(),
                2 * spec.latent_dim);
  check_network(checkpoint, prefix + ".prior", prior, spec.prior_input(), 2 * spec.latent_dim);
  check_network(checkpoint, prefix + ".decoder", decoder, spec.decoder_input(), spec.output_dim);
  if (checkpoint.contains(prefix + ".goal_offsets")) {  // absent: level-1 files, {1}
    const int64_t count = checkpoint.at(prefix + ".goal_offsets").shape.at(0);
    std::vector<double> offsets(static_cast<size_t>(count));
    checkpoint.get(prefix + ".goal_offsets", {count}, std::span<double>(offsets));
    spec.goal_offsets.assign(offsets.begin(), offsets.end());
  }
  double clip = 5.0;
  checkpoint.get(prefix + ".obs_clip", {1}, std::span<double>(&clip, 1));
  LatentLevel level(spec, encoder, prior, decoder, static_cast<float>(clip));
  level.load_into(checkpoint, prefix);
  return level;
}

void LatentLevel::init(uint64_t seed) {
  const uint64_t key =
      nn::mix64(seed ^ nn::mix64(0x5059524Dull + static_cast<uint64_t>(spec_.level)));
  encoder_.init(nn::mix64(key ^ 1));
  prior_.init(nn::mix64(key ^ 2));
  decoder_.init(nn::mix64(key ^ 3));
}

void LatentLevel::set_matmul_precision(nn::MatmulPrecision precision) {
  encoder_.set_matmul_precision(precision);
  prior_.set_matmul_precision(precision);
  decoder_.set_matmul_precision(precision);
}

void LatentLevel::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  const std::vector<double> spec = spec_values(spec_);
  checkpoint.put(prefix + ".spec", {kSpecFields}, std::span<const double>(spec));
  const std::vector<double> offsets(spec_.goal_offsets.begin(), spec_.goal_offsets.end());
  checkpoint.put(prefix + ".goal_offsets", {static_cast<int64_t>(offsets.size())},
                 std::span<const double>(offsets));
  nn::save_mlp(checkpoint, prefix + ".encoder", encoder_);
  nn::save_mlp(checkpoint, prefix + ".prior", prior_);
  nn::save_mlp(checkpoint, prefix + ".decoder", decoder_);
  nn::save_normalizer(checkpoint, prefix + ".obs_norm", normalizer_);
  const double clip = normalizer_.clip();
  checkpoint.put(prefix + ".obs_clip", {1}, std::span<const double>(&clip, 1));
}

void LatentLevel::load_into(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  nn::load_mlp(checkpoint, prefix + ".encoder", encoder_);
  nn::load_mlp(checkpoint, prefix + ".prior", prior_);
  nn::load_mlp(checkpoint, prefix + ".decoder", decoder_);
  nn::load_normalizer(checkpoint, prefix + ".obs_norm", normalizer_);
  refresh_proprio_normalizer();
}

void LatentLevel::update_statistics(const float* rows, int count) {
  normalizer_.update(rows, count);
  refresh_proprio_normalizer();
}

std::span<const int64_t> LatentLevel::update_statistics(const float* rows, int count,
                                                        nn::RankReducer& reducer) {
  const std::span<const int64_t> counts = reducer.update(normalizer_, rows, count);
  refresh_proprio_normalizer();
  return counts;
}

void LatentLevel::refresh_proprio_normalizer() { proprio_normalizer_.copy_columns(normalizer_, 0); }

int64_t LatentLevel::parameter_count() const {
  return static_cast<int64_t>(encoder_.parameters().size() + prior_.parameters().size() +
                              decoder_.parameters().size());
}

void split_gaussian_head(const LevelSpec& spec, const float* heads, int rows, float* mean,
                         float* log_std) {
  const int d = spec.latent_dim;
  const float low = static_cast<float>(spec.logvar_min), high = static_cast<float>(spec.logvar_max);
  for (int r = 0; r < rows; ++r) {
    const float* head = heads + static_cast<size_t>(r) * 2 * d;
    std::copy(head, head + d, mean + static_cast<size_t>(r) * d);
    for (int i = 0; i < d; ++i)
      log_std[static_cast<size_t>(r) * d + i] = 0.5f * std::clamp(head[d + i], low, high);
  }
}

void split_gaussian_head_backward(const LevelSpec& spec, const float* heads, int rows,
                                  const float* d_mean, const float* d_log_std, float* d_heads) {
  const int d = spec.latent_dim;
  const float low = static_cast<float>(spec.logvar_min), high = static_cast<float>(spec.logvar_max);
  for (int r = 0; r < rows; ++r) {
    const float* head = heads + static_cast<size_t>(r) * 2 * d;
    float* out = d_heads + static_cast<size_t>(r) * 2 * d;
    std::copy(d_mean + static_cast<size_t>(r) * d, d_mean + static_cast<size_t>(r + 1) * d, out);
    for (int i = 0; i < d; ++i) {
      const float lv = head[d + i];
      out[d + i] =
          lv >= low && lv <= high ? 0.5f * d_log_std[static_cast<size_t>(r) * d + i] : 0.0f;
    }
  }
}

void prior_mean_plus_residual(LatentLevel& level, std::span<const int> envs,
                              const nn::Tensor<float>& proprio, const float* residuals,
                              int residual_stride, nn::Tensor<float>& inputs, float* z) {
  const int rows = static_cast<int>(envs.size()), d = level.spec().latent_dim;
  if (rows == 0) return;
  const size_t width = static_cast<size_t>(level.spec().proprio_dim);
  for (int i = 0; i < rows; ++i)
    std::memcpy(inputs.row(i), proprio.row(envs[static_cast<size_t>(i)]), sizeof(float) * width);
  level.proprio_normalizer().normalize(inputs.data(), inputs.data(), rows);
  const float* heads = level.prior().infer(inputs.data(), rows);  // [rows, 2 d]: mean, log-var
  for (int i = 0; i < rows; ++i) {
    const size_t e = static_cast<size_t>(envs[static_cast<size_t>(i)]);
    const float* mean = heads + static_cast<size_t>(i) * 2 * d;
    const float* dz = residuals + e * static_cast<size_t>(residual_stride);
    for (int j = 0; j < d; ++j) z[e * d + j] = mean[j] + dz[j];
  }
}

}  // namespace mpyr::pyramid
