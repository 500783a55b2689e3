// Adam update loop: element-wise, so it splits over OpenMP threads without changing results.
#include "nn/adam.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpyr::nn {

template <class T>
Adam<T>::Adam(int64_t parameter_count, AdamConfig config)
    : config_(config),
      m_(static_cast<size_t>(parameter_count), T(0)),
      v_(static_cast<size_t>(parameter_count), T(0)) {}

template <class T>
void Adam<T>::step(std::span<T> parameters, std::span<const T> gradients, double lr) {
  if (parameters.size() != m_.size() || gradients.size() != m_.size())
    throw std::invalid_argument("Adam::step: optimiser holds " + std::to_string(m_.size()) +
                                " moments but got " + std::to_string(parameters.size()) +
                                " parameters and " + std::to_string(gradients.size()) +
                                " gradients");
  ++steps_;
  const double correction1 = 1.0 - std::pow(config_.beta1, static_cast<double>(steps_));
  const double correction2 = 1.0 - std::pow(config_.beta2, static_cast<double>(steps_));
  const T step_size = static_cast<T>(lr / correction1);
  const T inv_sqrt_correction2 = static_cast<T>(1.0 / std::sqrt(correction2));
  const T beta1 = static_cast<T>(config_.beta1), beta2 = static_cast<T>(config_.beta2);
  const T epsilon = static_cast<T>(config_.epsilon);
  const int64_t count = static_cast<int64_t>(m_.size());
  T* p = parameters.data();
  const T* g = gradients.data();
  T* m = m_.data();
  T* v = v_.data();
#pragma omp parallel for schedule(static) if (count > 65536)
  for (int64_t i = 0; i < count; ++i) {
    m[i] = beta1 * m[i] + (T(1) - beta1) * g[i];
    v[i] = beta2 * v[i] + (T(1) - beta2) * g[i] * g[i];
    p[i] -= step_size * m[i] / (std::sqrt(v[i]) * inv_sqrt_correction2 + epsilon);
  }
}

template class Adam<float>;
template class Adam<double>;

}  // namespace mpyr::nn
