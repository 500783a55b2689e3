// Mean squared error over all elements. Like every backward in nn/ outside Linear, the gradient
// is added into d_prediction (scaled by `scale`), so several loss terms can share one buffer.
#pragma once

#include <cstdint>

namespace mpyr::nn {

// Returns mean((prediction - target)^2) over count elements; if d_prediction is not null, adds
// scale * dL/d(prediction) = scale * 2 (prediction - target) / count into it.
template <class T>
double mse_loss(const T* prediction, const T* target, int64_t count, T* d_prediction = nullptr,
                T scale = T(1));

}  // namespace mpyr::nn
