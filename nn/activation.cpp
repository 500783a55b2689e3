// Activation kernels. Each loop is element-wise with no data-dependent control flow beyond
// selects, so GCC vectorises it and results do not depend on how rows are split over threads.
#include "nn/activation.hpp"

#include <cmath>

#include "nn/fast_math.hpp"

namespace mpyr::nn {

std::string_view activation_name(Activation activation) {
  switch (activation) {
    case Activation::Identity:
      return "identity";
    case Activation::ReLU:
      return "relu";
    case Activation::SiLU:
      return "silu";
    case Activation::ELU:
      return "elu";
    case Activation::Tanh:
      return "tanh";
  }
  return "unknown";
}

std::optional<Activation> parse_activation(std::string_view name) {
  for (Activation activation : {Activation::Identity, Activation::ReLU, Activation::SiLU,
                                Activation::ELU, Activation::Tanh}) {
    if (activation_name(activation) == name) return activation;
  }
  return std::nullopt;
}

namespace {

// float uses exp_fast; double keeps libm's accuracy for the finite-difference reference.
template <class T>
T expm1_for(T x) {
  if constexpr (sizeof(T) == sizeof(double)) {
    return std::expm1(x);
  } else {
    return exp_fast(x) - T(1);
  }
}

}  // namespace

template <class T>
void activation_forward(Activation activation, const T* pre, T* post, int64_t count) {
  switch (activation) {
    case Activation::Identity:
      if (post != pre)
        for (int64_t i = 0; i < count; ++i) post[i] = pre[i];
      return;
    case Activation::ReLU:
      for (int64_t i = 0; i < count; ++i) post[i] = pre[i] > T(0) ? pre[i] : T(0);
      return;
    case Activation::SiLU:
      for (int64_t i = 0; i < count; ++i) post[i] = pre[i] / (T(1) + exp_fast(-pre[i]));
      return;
    case Activation::ELU:
      for (int64_t i = 0; i < count; ++i) {
        const T x = pre[i];
        post[i] = x > T(0) ? x : expm1_for(x < T(0) ? x : T(0));
      }
      return;
    case Activation::Tanh:
      // tanh(x) = 1 - 2 / (exp(2x) + 1) is exact at both tails, where exp saturates.
      for (int64_t i = 0; i < count; ++i) post[i] = T(1) - T(2) / (exp_fast(T(2) * pre[i]) + T(1));
      return;
  }
}

template <class T>
void activation_backward(Activation activation, const T* pre, const T* post, const T* d_post,
                         T* d_pre, int64_t count) {
  switch (activation) {
    case Activation::Identity:
      if (d_pre != d_post)
        for (int64_t i = 0; i < count; ++i) d_pre[i] = d_post[i];
      return;
    case Activation::ReLU:
      for (int64_t i = 0; i < count; ++i) d_pre[i] = pre[i] > T(0) ? d_post[i] : T(0);
      return;
    case Activation::SiLU:
      // d/dx x*s(x) = s * (1 + x * (1 - s)); s is recomputed rather than stored to save memory.
      for (int64_t i = 0; i < count; ++i) {
        const T sigmoid = T(1) / (T(1) + exp_fast(-pre[i]));
        d_pre[i] = d_post[i] * sigmoid * (T(1) + pre[i] * (T(1) - sigmoid));
      }
      return;
    case Activation::ELU:
      for (int64_t i = 0; i < count; ++i)
        d_pre[i] = pre[i] > T(0) ? d_post[i] : d_post[i] * (post[i] + T(1));
      return;
    case Activation::Tanh:
      for (int64_t i = 0; i < count; ++i) d_pre[i] = d_post[i] * (T(1) - post[i] * post[i]);
      return;
  }
}

template void activation_forward<float>(Activation, const float*, float*, int64_t);
template void activation_forward<double>(Activation, const double*, double*, int64_t);
template void activation_backward<float>(Activation, const float*, const float*, const float*,
                                         float*, int64_t);
template void activation_backward<double>(Activation, const double*, const double*, const double*,
                                          double*, int64_t);

}  // namespace mpyr::nn
