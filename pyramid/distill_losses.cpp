// Reconstruction and masked AR(1) terms with their gradients.
#include "pyramid/distill_losses.hpp"

#include <cmath>
#include <cstddef>

namespace mpyr::pyramid {

template <class T>
double reconstruction_l2(const T* x, const T* target, int rows, int dim, T* d_x, T scale,
                         int mean_over) {
  if (rows <= 0) return 0.0;
  double total = 0.0;
  const double per_row = 1.0 / (mean_over > 0 ? mean_over : rows);
  for (int r = 0; r < rows; ++r) {
    const T* a = x + static_cast<size_t>(r) * dim;
    const T* b = target + static_cast<size_t>(r) * dim;
    double squared = 0.0;
    for (int i = 0; i < dim; ++i)
      squared += (static_cast<double>(a[i]) - b[i]) * (static_cast<double>(a[i]) - b[i]);
    const double norm = std::sqrt(squared);
    total += norm;
    if (d_x == nullptr || norm == 0.0) continue;
    const double g = static_cast<double>(scale) * per_row / norm;
    T* d = d_x + static_cast<size_t>(r) * dim;
    for (int i = 0; i < dim; ++i) d[i] += static_cast<T>(g * (static_cast<double>(a[i]) - b[i]));
  }
  return total * per_row;
}

int ar1_pairs(const unsigned char* continues, int rows) {
  int pairs = 0;
  for (int r = 1; r < rows; ++r) pairs += continues[r] != 0;
  return pairs;
}

template <class T>
double ar1_masked_l2(const T* mean, const unsigned char* continues, int rows, int dim, T phi,
                     T* d_mean, T scale, int mean_over) {
  const int pairs = ar1_pairs(continues, rows);
  if (pairs == 0) return 0.0;
  const double per_pair = 1.0 / (mean_over > 0 ? mean_over : pairs);
  double total = 0.0;
  for (int r = 1; r < rows; ++r) {
    if (!continues[r]) continue;
    const T* now = mean + static_cast<size_t>(r) * dim;
    const T* before = now - dim;
    double squared = 0.0;
    for (int i = 0; i < dim; ++i) {
      const double e = static_cast<double>(now[i]) - static_cast<double>(phi) * before[i];
      squared += e * e;
    }
    const double norm = std::sqrt(squared);
    total += norm;
    if (d_mean == nullptr || norm == 0.0) continue;
    const double g = static_cast<double>(scale) * per_pair / norm;
    T* d_now = d_mean + static_cast<size_t>(r) * dim;
    T* d_before = d_now - dim;
    for (int i = 0; i < dim; ++i) {
      const double e = static_cast<double>(now[i]) - static_cast<double>(phi) * before[i];
      d_now[i] += static_cast<T>(g * e);
      d_before[i] -= static_cast<T>(g * static_cast<double>(phi) * e);
    }
  }
  return total * per_pair;
}

template double reconstruction_l2<float>(const float*, const float*, int, int, float*, float, int);
template double reconstruction_l2<double>(const double*, const double*, int, int, double*, double,
                                          int);
template double ar1_masked_l2<float>(const float*, const unsigned char*, int, int, float, float*,
                                     float, int);
template double ar1_masked_l2<double>(const double*, const unsigned char*, int, int, double,
                                      double*, double, int);

}  // namespace mpyr::pyramid
