// AR(1) penalty kernel.
#include "nn/smoothness.hpp"

namespace mpyr::nn {

template <class T>
double ar1_smoothness(const T* z, int steps, int rows, int dim, T phi, T* d_z, T scale) {
  if (steps < 2 || rows == 0) return 0.0;
  const int64_t step_size = static_cast<int64_t>(rows) * dim;
  const double transitions = static_cast<double>(steps - 1) * rows;
  const T factor = scale * T(2) / static_cast<T>(transitions);
  double sum = 0.0;
  for (int t = 1; t < steps; ++t) {
    const T* current = z + t * step_size;
    const T* previous = current - step_size;
    for (int64_t i = 0; i < step_size; ++i) {
      const T residual = current[i] - phi * previous[i];
      sum += static_cast<double>(residual) * static_cast<double>(residual);
      if (d_z != nullptr) {
        d_z[t * step_size + i] += factor * residual;
        d_z[(t - 1) * step_size + i] -= factor * phi * residual;
      }
    }
  }
  return sum / transitions;
}

template double ar1_smoothness<float>(const float*, int, int, int, float, float*, float);
template double ar1_smoothness<double>(const double*, int, int, int, double, double*, double);

}  // namespace mpyr::nn
