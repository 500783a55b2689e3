// PPO loss terms and their explicit gradients; double instantiation is for gradient checks.
#include "rl/ppo_loss.hpp"

#include <algorithm>
#include <cmath>

namespace mpyr::rl {

template <class T>
PpoLossTerms ppo_loss(const PpoLossConfig& config, int batch, const T* new_log_prob, const T* old_log_prob,
                      const T* advantage, const T* new_value, const T* old_value, const T* returns,
                      const T* entropy, T* d_new_log_prob, T* d_new_value, T* d_entropy,
                      int mean_over) {
  PpoLossTerms terms;
  if (batch <= 0) return terms;
  const double inv_batch = 1.0 / (mean_over > 0 ? mean_over : batch);
  const double eps = config.clip_ratio;
  for (int i = 0; i < batch; ++i) {
    const double log_ratio = static_cast<double>(new_log_prob[i]) - old_log_prob[i];
    const double ratio = std::exp(log_ratio);
    const double a = advantage[i];
    const double unclipped = ratio * a;
    const double clipped = std::clamp(ratio, 1.0 - eps, 1.0 + eps) * a;
    // min(ρA, clip(ρ)A) picks the clipped (constant) branch only when it is strictly smaller.
    const bool clip_active = clipped < unclipped;
    terms.policy -= (clip_active ? clipped : unclipped) * inv_batch;
    d_new_log_prob[i] = static_cast<T>(clip_active ? 0.0 : -unclipped * inv_batch);
    terms.clip_fraction += (std::fabs(ratio - 1.0) > eps) * inv_batch;
    terms.approx_kl += ((ratio - 1.0) - log_ratio) * inv_batch;

    const double v = new_value[i], target = returns[i];
    double error = v - target;
    double d_error_d_v = 1.0;
    if (config.clip_value) {
      const double v_old = old_value[i];
      const double v_clipped = v_old + std::clamp(v - v_old, -config.value_clip, config.value_clip);
      const double clipped_error = v_clipped - target;
      if (clipped_error * clipped_error > error * error) {
        error = clipped_error;
        d_error_d_v = std::fabs(v - v_old) < config.value_clip ? 1.0 : 0.0;
      }
    }
    terms.value += error * error * inv_batch;
    d_new_value[i] = static_cast<T>(config.value_coef * 2.0 * error * d_error_d_v * inv_batch);

    if (entropy) terms.entropy += static_cast<double>(entropy[i]) * inv_batch;
    if (d_entropy) d_entropy[i] = static_cast<T>(-config.entropy_coef * inv_batch);
  }
  terms.total = terms.policy + config.value_coef * terms.value - config.entropy_coef * terms.entropy;
  return terms;
}

void normalize_advantages(float* advantage, int64_t count) {
  if (count <= 0) return;
  double mean = 0.0;
  for (int64_t i = 0; i < count; ++i) mean += advantage[i];
  mean /= static_cast<double>(count);
  double variance = 0.0;
  for (int64_t i = 0; i < count; ++i) variance += (advantage[i] - mean) * (advantage[i] - mean);
  variance /= static_cast<double>(count);
  const double scale = 1.0 / (std::sqrt(variance) + 1e-8);
  for (int64_t i = 0; i < count; ++i) advantage[i] = static_cast<float>((advantage[i] - mean) * scale);
}

template PpoLossTerms ppo_loss<float>(const PpoLossConfig&, int, const float*, const float*, const float*,
                                      const float*, const float*, const float*, const float*, float*, float*,
                                      float*, int);
template PpoLossTerms ppo_loss<double>(const PpoLossConfig&, int, const double*, const double*, const double*,
                                       const double*, const double*, const double*, const double*, double*,
                                       double*, double*, int);

}  // namespace mpyr::rl
