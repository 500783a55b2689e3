// Categorical kernels; log-softmax subtracts the row maximum so large logits stay finite.
#include "nn/categorical.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpyr::nn {
namespace {

template <class T>
T log_sum_exp(const T* row, int classes) {
  const T peak = *std::max_element(row, row + classes);
  T sum = T(0);
  for (int k = 0; k < classes; ++k) sum += std::exp(row[k] - peak);
  return peak + std::log(sum);
}

void check_action(int action, int classes, int row) {
  if (action < 0 || action >= classes)
    throw std::out_of_range("categorical: action " + std::to_string(action) + " of row " +
                            std::to_string(row) + " is outside [0, " + std::to_string(classes) +
                            ")");
}

}  // namespace

template <class T>
void categorical_log_softmax(const T* logits, int batch, int classes, T* log_probs) {
  for (int row = 0; row < batch; ++row) {
    const T* in = logits + static_cast<int64_t>(row) * classes;
    const T normaliser = log_sum_exp(in, classes);
    for (int k = 0; k < classes; ++k)
      log_probs[static_cast<int64_t>(row) * classes + k] = in[k] - normaliser;
  }
}

template <class T>
void categorical_sample(const T* logits, int batch, int classes, Random& random, int* actions) {
  for (int row = 0; row < batch; ++row) {
    const T* in = logits + static_cast<int64_t>(row) * classes;
    const T normaliser = log_sum_exp(in, classes);
    const double u = random.uniform();
    double cumulative = 0.0;
    int chosen = classes - 1;  // rounding may leave the CDF just below 1
    for (int k = 0; k < classes; ++k) {
      cumulative += std::exp(static_cast<double>(in[k] - normaliser));
      if (u < cumulative) {
        chosen = k;
        break;
      }
    }
    actions[row] = chosen;
  }
}

template <class T>
void categorical_log_prob(const T* logits, int batch, int classes, const int* actions,
                          T* log_prob) {
  for (int row = 0; row < batch; ++row) {
    check_action(actions[row], classes, row);
    const T* in = logits + static_cast<int64_t>(row) * classes;
    log_prob[row] = in[actions[row]] - log_sum_exp(in, classes);
  }
}

template <class T>
void categorical_log_prob_backward(const T* logits, int batch, int classes, const int* actions,
                                   const T* d_log_prob, T* d_logits) {
  for (int row = 0; row < batch; ++row) {
    check_action(actions[row], classes, row);
    const T* in = logits + static_cast<int64_t>(row) * classes;
    T* out = d_logits + static_cast<int64_t>(row) * classes;
    const T normaliser = log_sum_exp(in, classes);
    // d log p_a / d logit_k = [k == a] - p_k.
    for (int k = 0; k < classes; ++k)
      out[k] +=
          d_log_prob[row] * ((k == actions[row] ? T(1) : T(0)) - std::exp(in[k] - normaliser));
  }
}

template <class T>
void categorical_entropy(const T* logits, int batch, int classes, T* entropy) {
  for (int row = 0; row < batch; ++row) {
    const T* in = logits + static_cast<int64_t>(row) * classes;
    const T normaliser = log_sum_exp(in, classes);
    T sum = T(0);
    for (int k = 0; k < classes; ++k) {
      const T log_p = in[k] - normaliser;
      sum -= std::exp(log_p) * log_p;
    }
    entropy[row] = sum;
  }
}

template <class T>
void categorical_entropy_backward(const T* logits, int batch, int classes, const T* d_entropy,
                                  T* d_logits) {
  for (int row = 0; row < batch; ++row) {
    const T* in = logits + static_cast<int64_t>(row) * classes;
    T* out = d_logits + static_cast<int64_t>(row) * classes;
    const T normaliser = log_sum_exp(in, classes);
    T entropy = T(0);
    for (int k = 0; k < classes; ++k) {
      const T log_p = in[k] - normaliser;
      entropy -= std::exp(log_p) * log_p;
    }
    // dH / d logit_k = -p_k (log p_k + H).
    for (int k = 0; k < classes; ++k) {
      const T log_p = in[k] - normaliser;
      out[k] -= d_entropy[row] * std::exp(log_p) * (log_p + entropy);
    }
  }
}

#define MPYR_NN_CATEGORICAL_INSTANTIATE(T)                                                      \
  template void categorical_log_softmax<T>(const T*, int, int, T*);                             \
  template void categorical_sample<T>(const T*, int, int, Random&, int*);                       \
  template void categorical_log_prob<T>(const T*, int, int, const int*, T*);                    \
  template void categorical_log_prob_backward<T>(const T*, int, int, const int*, const T*, T*); \
  template void categorical_entropy<T>(const T*, int, int, T*);                                 \
  template void categorical_entropy_backward<T>(const T*, int, int, const T*, T*);
MPYR_NN_CATEGORICAL_INSTANTIATE(float)
MPYR_NN_CATEGORICAL_INSTANTIATE(double)
#undef MPYR_NN_CATEGORICAL_INSTANTIATE

}  // namespace mpyr::nn
