// Auxiliary imitation loss: Gaussian negative log-likelihood of guide actions and its gradient.
#include "rl/imitation_loss.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace mpyr::rl {

template <class T>
ImitationTerms imitation_loss(int batch, int dim, const T* mean, const T* log_std, const T* guide, double coef,
                              T* d_mean, int mean_over) {
  ImitationTerms terms;
  if (batch <= 0 || dim <= 0) return terms;
  const int rows = mean_over > 0 ? mean_over : batch;
  std::vector<double> inv_var(static_cast<size_t>(dim));
  for (int a = 0; a < dim; ++a) inv_var[static_cast<size_t>(a)] = std::exp(-2.0 * static_cast<double>(log_std[a]));
  double loss = 0.0, squared = 0.0;
  const double scale = coef / rows;
  for (int b = 0; b < batch; ++b) {
    const size_t row = static_cast<size_t>(b) * static_cast<size_t>(dim);
    for (int a = 0; a < dim; ++a) {
      const double diff = static_cast<double>(mean[row + a]) - static_cast<double>(guide[row + a]);
      squared += diff * diff;
      loss += 0.5 * diff * diff * inv_var[static_cast<size_t>(a)];
      if (coef != 0.0) d_mean[row + a] += static_cast<T>(scale * diff * inv_var[static_cast<size_t>(a)]);
    }
  }
  terms.loss = loss / rows;
  terms.mean_square = squared / (static_cast<double>(rows) * dim);
  terms.rms_error = std::sqrt(terms.mean_square);
  return terms;
}

template ImitationTerms imitation_loss<float>(int, int, const float*, const float*, const float*, double, float*, int);
template ImitationTerms imitation_loss<double>(int, int, const double*, const double*, const double*, double, double*, int);

}  // namespace mpyr::rl
