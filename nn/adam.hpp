// Adam with bias correction (PyTorch's update: p -= lr / (1 - b1^t) * m / (sqrt(v) / sqrt(1 -
// b2^t) + eps)), over one flat parameter buffer such as Mlp::parameters().
#pragma once

#include <cstdint>
#include <span>

#include "nn/tensor.hpp"

namespace mpyr::nn {

struct AdamConfig {
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

template <class T>
class Adam {
 public:
  Adam(int64_t parameter_count, AdamConfig config = {});

  // One update with learning rate lr (from a Schedule, typically). Allocates nothing.
  void step(std::span<T> parameters, std::span<const T> gradients, double lr);

  int64_t steps() const { return steps_; }
  const AdamConfig& config() const { return config_; }
  // Moments, exposed for checkpoints.
  std::span<T> first_moment() { return {m_.data(), m_.size()}; }
  std::span<T> second_moment() { return {v_.data(), v_.size()}; }
  std::span<const T> first_moment() const { return {m_.data(), m_.size()}; }
  std::span<const T> second_moment() const { return {v_.data(), v_.size()}; }
  void set_steps(int64_t steps) { steps_ = steps; }

 private:
  AdamConfig config_;
  AlignedVector<T> m_;
  AlignedVector<T> v_;
  int64_t steps_ = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace mpyr::nn
