// The likelihood of a Mixture of Interfaces decision (paper appendix, "Mixture of Interfaces
// Interface Selection"): a choice g from a categorical selector and a residual from a diagonal
// Gaussian whose columns outside g's block are held at the mean (no effect, no gradient), so
//   log pi(g, dz) = log p(g | o) + log N(dz_g | mu_g(o), sigma),   H = H(p) + H(N).
// PPO's rollout and update score decisions with these; the backward adds into d_mean and d_logits.
#pragma once

#include "nn/gaussian.hpp"

namespace mpyr::rl {

// gaussian: [batch, dim] means and the shared log-std; actions [batch, dim] (held columns equal
// to their mean); logits [batch, choices]; choices [batch]. Writes log_prob and entropy [batch]
// (entropy may be null).
template <class T>
void option_log_prob(const nn::DiagGaussian<T>& gaussian, const T* actions, const T* logits,
                     int choices, const int* chosen, T* log_prob, T* entropy);
// Given d_log_prob and d_entropy [batch] (d_entropy may be null): adds dL/d_mean [batch, dim]
// and dL/d_logits [batch, choices]. The Gaussian's entropy has no gradient (its log-std is fixed).
template <class T>
void option_log_prob_backward(const nn::DiagGaussian<T>& gaussian, const T* actions,
                              const T* logits, int choices, const int* chosen, const T* d_log_prob,
                              const T* d_entropy, T* d_mean, T* d_logits);

}  // namespace mpyr::rl
