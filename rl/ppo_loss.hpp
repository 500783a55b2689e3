// The PPO objective of the paper's appendix ("PPO Objective for Temporally Extended Decisions"):
// L = L_π + c_V L_V - c_H H, over a minibatch of decisions, with its gradient w.r.t. the new
// log-probabilities, values and entropies (the networks' backward passes take it from there).
#pragma once

#include <cstdint>

namespace mpyr::rl {

struct PpoLossConfig {
  double clip_ratio = 0.2;  // ε of clip(ρ, 1-ε, 1+ε)
  // Value clipping (rl_games' clip_value): L_V = mean(max((V-V̂)², (V_old + clip(V-V_old, ±ε_V) - V̂)²)).
  // Off by default: the paper's L_V is the plain squared error.
  bool clip_value = false;
  double value_clip = 0.2;
  // L_V = mean((V - V̂)²) without rl_games' factor 0.5, so 2.5 here weighs the value loss like
  // rl_games' critic_coef 5 (PHC's setting) in its loss a_loss + 0.5 * critic_coef * c_loss.
  double value_coef = 2.5;
  double entropy_coef = 0.0;  // PHC trains with a fixed log-std, where H is a constant anyway
};

struct PpoLossTerms {
  double policy = 0.0;         // L_π
  double value = 0.0;          // L_V
  double entropy = 0.0;        // mean H
  double total = 0.0;          // L_π + c_V L_V - c_H H
  double clip_fraction = 0.0;  // share of samples with |ρ - 1| > ε
  double approx_kl = 0.0;      // mean((ρ - 1) - log ρ), the low-variance estimator CleanRL logs
};

// All arrays [batch]. Advantages are used as given (normalise them beforehand). Writes (does not
// add) dL/d(new_log_prob), dL/d(new_value) and dL/d(entropy); entropy and d_entropy may be null
// (no entropy term). At a kink (ρ exactly at 1±ε) the unclipped branch's gradient is taken.
// mean_over (0: batch) is the minibatch the means run over: a rank of a data-parallel run holds
// `batch` of its mean_over rows, and the ranks' terms and gradients sum to the whole minibatch's.
template <class T>
PpoLossTerms ppo_loss(const PpoLossConfig& config, int batch, const T* new_log_prob, const T* old_log_prob,
                      const T* advantage, const T* new_value, const T* old_value, const T* returns,
                      const T* entropy, T* d_new_log_prob, T* d_new_value, T* d_entropy,
                      int mean_over = 0);

// In place: (A - mean) / (std + 1e-8) with the population std, as rl_games does over the whole
// batch of a PPO update before the epochs.
void normalize_advantages(float* advantage, int64_t count);

}  // namespace mpyr::rl
