// Diagonal Gaussian over rows of a batch: reparameterised sampling, log-probability, entropy and
// KL between two of them (the VAE prior term), each with its backward. log_std is either one
// shared row (a fixed or learned state-independent log-std) or one row per batch row.
// Backward functions add into their gradient arrays; a null gradient pointer is skipped, which
// is how a fixed log-std is expressed.
#pragma once

#include <cstdint>

#include "nn/random.hpp"

namespace mpyr::nn {

template <class T>
struct DiagGaussian {
  const T* mean;     // [batch, dim]
  const T* log_std;  // [dim] if shared_log_std, else [batch, dim]
  bool shared_log_std;
  int batch;
  int dim;

  const T* log_std_row(int row) const {
    return shared_log_std ? log_std : log_std + static_cast<int64_t>(row) * dim;
  }
};

template <class T>
struct DiagGaussianGrad {
  T* d_mean = nullptr;     // [batch, dim]
  T* d_log_std = nullptr;  // same layout as DiagGaussian::log_std (shared: summed over rows)
};

// Standard normal noise for the reparameterisation, from a counter-based stream.
template <class T>
void fill_standard_normal(T* out, int64_t count, Random& random);

// sample = mean + exp(log_std) * noise.
template <class T>
void gaussian_sample(const DiagGaussian<T>& gaussian, const T* noise, T* sample);
// Pathwise gradient of a loss through the sample: d_mean += d_sample,
// d_log_std += d_sample * exp(log_std) * noise.
template <class T>
void gaussian_sample_backward(const DiagGaussian<T>& gaussian, const T* noise, const T* d_sample,
                              const DiagGaussianGrad<T>& grad);

// log_prob[row] = sum over dim of log N(x | mean, exp(log_std)^2).
template <class T>
void gaussian_log_prob(const DiagGaussian<T>& gaussian, const T* x, T* log_prob);
// Given d_log_prob [batch]; d_x (dL/dx, also added into) may be null.
template <class T>
void gaussian_log_prob_backward(const DiagGaussian<T>& gaussian, const T* x, const T* d_log_prob,
                                const DiagGaussianGrad<T>& grad, T* d_x = nullptr);

// entropy[row] = sum over dim of (log_std + 0.5 log(2 pi e)).
template <class T>
void gaussian_entropy(const DiagGaussian<T>& gaussian, T* entropy);
template <class T>
void gaussian_entropy_backward(const DiagGaussian<T>& gaussian, const T* d_entropy,
                               const DiagGaussianGrad<T>& grad);

// kl[row] = KL(q || p) summed over dim; q is the posterior (encoder), p the learned prior.
template <class T>
void gaussian_kl(const DiagGaussian<T>& q, const DiagGaussian<T>& p, T* kl);
template <class T>
void gaussian_kl_backward(const DiagGaussian<T>& q, const DiagGaussian<T>& p, const T* d_kl,
                          const DiagGaussianGrad<T>& grad_q, const DiagGaussianGrad<T>& grad_p);

}  // namespace mpyr::nn
