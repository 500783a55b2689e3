// Norm accumulated in double in buffer order: the same value for any thread count.
#include "nn/grad_clip.hpp"

#include <cmath>

namespace mpyr::nn {

template <class T>
double global_grad_norm(std::initializer_list<std::span<const T>> gradients) {
  double sum = 0.0;
  for (std::span<const T> buffer : gradients)
    for (T value : buffer) sum += static_cast<double>(value) * static_cast<double>(value);
  return std::sqrt(sum);
}

template <class T>
double clip_grad_norm(std::initializer_list<std::span<T>> gradients, double max_norm) {
  double sum = 0.0;
  for (std::span<T> buffer : gradients)
    for (T value : buffer) sum += static_cast<double>(value) * static_cast<double>(value);
  const double norm = std::sqrt(sum);
  const double factor = max_norm / (norm + 1e-6);
  if (factor < 1.0) {
    for (std::span<T> buffer : gradients)
      for (T& value : buffer) value = static_cast<T>(value * factor);
  }
  return norm;
}

template double clip_grad_norm<float>(std::initializer_list<std::span<float>>, double);
template double clip_grad_norm<double>(std::initializer_list<std::span<double>>, double);
template double global_grad_norm<float>(std::initializer_list<std::span<const float>>);
template double global_grad_norm<double>(std::initializer_list<std::span<const double>>);

}  // namespace mpyr::nn
