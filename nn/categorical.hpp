// Categorical distribution over K classes from unnormalised logits [batch, K]: the Mixture of
// Interfaces selector. Backward functions add into d_logits.
#pragma once

#include <cstdint>

#include "nn/random.hpp"

namespace mpyr::nn {

// log_probs[row, k] = logits[row, k] - logsumexp(logits[row, :]).
template <class T>
void categorical_log_softmax(const T* logits, int batch, int classes, T* log_probs);
// One draw per row by inverting the CDF with random.uniform().
template <class T>
void categorical_sample(const T* logits, int batch, int classes, Random& random, int* actions);
template <class T>
void categorical_log_prob(const T* logits, int batch, int classes, const int* actions, T* log_prob);
template <class T>
void categorical_log_prob_backward(const T* logits, int batch, int classes, const int* actions,
                                   const T* d_log_prob, T* d_logits);
template <class T>
void categorical_entropy(const T* logits, int batch, int classes, T* entropy);
template <class T>
void categorical_entropy_backward(const T* logits, int batch, int classes, const T* d_entropy,
                                  T* d_logits);

}  // namespace mpyr::nn
