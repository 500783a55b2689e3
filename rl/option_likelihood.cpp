// Joint selector + Gaussian likelihood of Mixture of Interfaces decisions, over the nn
// distributions; float for PPO, double for the gradient checks.
#include "rl/option_likelihood.hpp"

#include <vector>

#include "nn/categorical.hpp"

namespace mpyr::rl {

template <class T>
void option_log_prob(const nn::DiagGaussian<T>& gaussian, const T* actions, const T* logits,
                     int choices, const int* chosen, T* log_prob, T* entropy) {
  const int batch = gaussian.batch;
  nn::gaussian_log_prob(gaussian, actions, log_prob);
  thread_local std::vector<T> part;
  part.resize(static_cast<size_t>(batch));
  nn::categorical_log_prob(logits, batch, choices, chosen, part.data());
  for (int i = 0; i < batch; ++i) log_prob[i] += part[static_cast<size_t>(i)];
  if (!entropy) return;
  nn::gaussian_entropy(gaussian, entropy);
  nn::categorical_entropy(logits, batch, choices, part.data());
  for (int i = 0; i < batch; ++i) entropy[i] += part[static_cast<size_t>(i)];
}

template <class T>
void option_log_prob_backward(const nn::DiagGaussian<T>& gaussian, const T* actions,
                              const T* logits, int choices, const int* chosen, const T* d_log_prob,
                              const T* d_entropy, T* d_mean, T* d_logits) {
  nn::gaussian_log_prob_backward(gaussian, actions, d_log_prob, {d_mean, nullptr});
  nn::categorical_log_prob_backward(logits, gaussian.batch, choices, chosen, d_log_prob, d_logits);
  if (d_entropy)
    nn::categorical_entropy_backward(logits, gaussian.batch, choices, d_entropy, d_logits);
}

template void option_log_prob<float>(const nn::DiagGaussian<float>&, const float*, const float*,
                                     int, const int*, float*, float*);
template void option_log_prob<double>(const nn::DiagGaussian<double>&, const double*, const double*,
                                      int, const int*, double*, double*);
template void option_log_prob_backward<float>(const nn::DiagGaussian<float>&, const float*,
                                              const float*, int, const int*, const float*,
                                              const float*, float*, float*);
template void option_log_prob_backward<double>(const nn::DiagGaussian<double>&, const double*,
                                               const double*, int, const int*, const double*,
                                               const double*, double*, double*);

}  // namespace mpyr::rl
