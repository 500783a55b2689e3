// MSE kernel; the sum runs in double so the loss value does not drift with batch size.
#include "nn/mse.hpp"

namespace mpyr::nn {

template <class T>
double mse_loss(const T* prediction, const T* target, int64_t count, T* d_prediction, T scale) {
  if (count == 0) return 0.0;
  double sum = 0.0;
  for (int64_t i = 0; i < count; ++i) {
    const double error = static_cast<double>(prediction[i]) - static_cast<double>(target[i]);
    sum += error * error;
  }
  if (d_prediction != nullptr) {
    const T factor = scale * T(2) / static_cast<T>(count);
    for (int64_t i = 0; i < count; ++i) d_prediction[i] += factor * (prediction[i] - target[i]);
  }
  return sum / static_cast<double>(count);
}

template double mse_loss<float>(const float*, const float*, int64_t, float*, float);
template double mse_loss<double>(const double*, const double*, int64_t, double*, double);

}  // namespace mpyr::nn
