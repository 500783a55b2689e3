// Diagonal Gaussian kernels. Per-row sums run in the scalar type in dim order, so results are
// the same whatever the batch split. std::exp here: dims are small (32 to 69) next to the MLPs.
#include "nn/gaussian.hpp"

#include <cmath>
#include <numbers>

namespace mpyr::nn {
namespace {

template <class T>
constexpr T kHalfLogTwoPi = T(0.91893853320467274178);  // 0.5 log(2 pi)

template <class T>
void add_log_std_grad(const DiagGaussian<T>& g, const DiagGaussianGrad<T>& grad, int row, int d,
                      T value) {
  if (grad.d_log_std == nullptr) return;
  const int64_t index = g.shared_log_std ? d : static_cast<int64_t>(row) * g.dim + d;
  grad.d_log_std[index] += value;
}

}  // namespace

template <class T>
void fill_standard_normal(T* out, int64_t count, Random& random) {
  for (int64_t i = 0; i < count; ++i) out[i] = static_cast<T>(random.normal());
}

template <class T>
void gaussian_sample(const DiagGaussian<T>& g, const T* noise, T* sample) {
  for (int row = 0; row < g.batch; ++row) {
    const T* log_std = g.log_std_row(row);
    const int64_t base = static_cast<int64_t>(row) * g.dim;
    for (int d = 0; d < g.dim; ++d)
      sample[base + d] = g.mean[base + d] + std::exp(log_std[d]) * noise[base + d];
  }
}

template <class T>
void gaussian_sample_backward(const DiagGaussian<T>& g, const T* noise, const T* d_sample,
                              const DiagGaussianGrad<T>& grad) {
  for (int row = 0; row < g.batch; ++row) {
    const T* log_std = g.log_std_row(row);
    const int64_t base = static_cast<int64_t>(row) * g.dim;
    for (int d = 0; d < g.dim; ++d) {
      if (grad.d_mean != nullptr) grad.d_mean[base + d] += d_sample[base + d];
      add_log_std_grad(g, grad, row, d,
                       d_sample[base + d] * std::exp(log_std[d]) * noise[base + d]);
    }
  }
}

template <class T>
void gaussian_log_prob(const DiagGaussian<T>& g, const T* x, T* log_prob) {
  for (int row = 0; row < g.batch; ++row) {
    const T* log_std = g.log_std_row(row);
    const int64_t base = static_cast<int64_t>(row) * g.dim;
    T sum = T(0);
    for (int d = 0; d < g.dim; ++d) {
      const T z = (x[base + d] - g.mean[base + d]) * std::exp(-log_std[d]);
      sum += T(-0.5) * z * z - log_std[d] - kHalfLogTwoPi<T>;
    }
    log_prob[row] = sum;
  }
}

template <class T>
void gaussian_log_prob_backward(const DiagGaussian<T>& g, const T* x, const T* d_log_prob,
                                const DiagGaussianGrad<T>& grad, T* d_x) {
  for (int row = 0; row < g.batch; ++row) {
    const T* log_std = g.log_std_row(row);
    const int64_t base = static_cast<int64_t>(row) * g.dim;
    const T upstream = d_log_prob[row];
    for (int d = 0; d < g.dim; ++d) {
      const T inv_std = std::exp(-log_std[d]);
      const T z = (x[base + d] - g.mean[base + d]) * inv_std;
      // d/dmean = z / std, d/dx = -z / std, d/dlog_std = z^2 - 1.
      if (grad.d_mean != nullptr) grad.d_mean[base + d] += upstream * z * inv_std;
      if (d_x != nullptr) d_x[base + d] -= upstream * z * inv_std;
      add_log_std_grad(g, grad, row, d, upstream * (z * z - T(1)));
    }
  }
}

template <class T>
void gaussian_entropy(const DiagGaussian<T>& g, T* entropy) {
  for (int row = 0; row < g.batch; ++row) {
    const T* log_std = g.log_std_row(row);
    T sum = T(0);
    for (int d = 0; d < g.dim; ++d) sum += log_std[d] + kHalfLogTwoPi<T> + T(0.5);
    entropy[row] = sum;
  }
}

template <class T>
void gaussian_entropy_backward(const DiagGaussian<T>& g, const T* d_entropy,
                               const DiagGaussianGrad<T>& grad) {
  for (int row = 0; row < g.batch; ++row)
    for (int d = 0; d < g.dim; ++d) add_log_std_grad(g, grad, row, d, d_entropy[row]);
}

template <class T>
void gaussian_kl(const DiagGaussian<T>& q, const DiagGaussian<T>& p, T* kl) {
  for (int row = 0; row < q.batch; ++row) {
    const T* log_std_q = q.log_std_row(row);
    const T* log_std_p = p.log_std_row(row);
    const int64_t base = static_cast<int64_t>(row) * q.dim;
    T sum = T(0);
    for (int d = 0; d < q.dim; ++d) {
      // Variance ratio from the log-stds directly: exp(2 (lq - lp)) cannot overflow where
      // exp(2 lq) / exp(2 lp) would.
      const T ratio = std::exp(T(2) * (log_std_q[d] - log_std_p[d]));
      const T delta = (q.mean[base + d] - p.mean[base + d]) * std::exp(-log_std_p[d]);
      sum += log_std_p[d] - log_std_q[d] + T(0.5) * (ratio + delta * delta) - T(0.5);
    }
    kl[row] = sum;
  }
}

template <class T>
void gaussian_kl_backward(const DiagGaussian<T>& q, const DiagGaussian<T>& p, const T* d_kl,
                          const DiagGaussianGrad<T>& grad_q, const DiagGaussianGrad<T>& grad_p) {
  for (int row = 0; row < q.batch; ++row) {
    const T* log_std_q = q.log_std_row(row);
    const T* log_std_p = p.log_std_row(row);
    const int64_t base = static_cast<int64_t>(row) * q.dim;
    const T upstream = d_kl[row];
    for (int d = 0; d < q.dim; ++d) {
      const T ratio = std::exp(T(2) * (log_std_q[d] - log_std_p[d]));
      const T inv_var_p = std::exp(T(-2) * log_std_p[d]);
      const T diff = q.mean[base + d] - p.mean[base + d];
      if (grad_q.d_mean != nullptr) grad_q.d_mean[base + d] += upstream * diff * inv_var_p;
      if (grad_p.d_mean != nullptr) grad_p.d_mean[base + d] -= upstream * diff * inv_var_p;
      add_log_std_grad(q, grad_q, row, d, upstream * (ratio - T(1)));
      add_log_std_grad(p, grad_p, row, d, upstream * (T(1) - ratio - diff * diff * inv_var_p));
    }
  }
}

#define MPYR_NN_GAUSSIAN_INSTANTIATE(T)                                                           \
  template void fill_standard_normal<T>(T*, int64_t, Random&);                                    \
  template void gaussian_sample<T>(const DiagGaussian<T>&, const T*, T*);                         \
  template void gaussian_sample_backward<T>(const DiagGaussian<T>&, const T*, const T*,           \
                                            const DiagGaussianGrad<T>&);                          \
  template void gaussian_log_prob<T>(const DiagGaussian<T>&, const T*, T*);                       \
  template void gaussian_log_prob_backward<T>(const DiagGaussian<T>&, const T*, const T*,         \
                                              const DiagGaussianGrad<T>&, T*);                    \
  template void gaussian_entropy<T>(const DiagGaussian<T>&, T*);                                  \
  template void gaussian_entropy_backward<T>(const DiagGaussian<T>&, const T*,                    \
                                             const DiagGaussianGrad<T>&);                         \
  template void gaussian_kl<T>(const DiagGaussian<T>&, const DiagGaussian<T>&, T*);               \
  template void gaussian_kl_backward<T>(const DiagGaussian<T>&, const DiagGaussian<T>&, const T*, \
                                        const DiagGaussianGrad<T>&, const DiagGaussianGrad<T>&);
MPYR_NN_GAUSSIAN_INSTANTIATE(float)
MPYR_NN_GAUSSIAN_INSTANTIATE(double)
#undef MPYR_NN_GAUSSIAN_INSTANTIATE

}  // namespace mpyr::nn
