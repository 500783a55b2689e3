// Linear layer kernels: one GEMM each for forward, dW and dx, plus one fused element-wise pass.
// Row loops split over OpenMP threads; the backward pass splits over column blocks instead.
#include "nn/linear.hpp"

#include <omp.h>

#include <algorithm>
#include <type_traits>

#include "nn/gemm.hpp"

namespace mpyr::nn {

namespace {

// pre += bias and post = activation(pre), row by row; rows of post are also rounded to bf16 into
// post16 when given (float only).
template <class T>
void bias_activation_forward(const T* bias, int batch, int out, Activation activation, T* pre, T* post,
                             bf16* post16) {
  const int64_t work = static_cast<int64_t>(batch) * out;
#pragma omp parallel for schedule(static) if (work > 32768)
  for (int row = 0; row < batch; ++row) {
    T* pre_row = pre + static_cast<int64_t>(row) * out;
    T* post_row = post + static_cast<int64_t>(row) * out;
    for (int col = 0; col < out; ++col) pre_row[col] += bias[col];
    activation_forward(activation, pre_row, post_row, out);
    if constexpr (std::is_same_v<T, float>) {
      if (post16 != nullptr) to_bf16_serial(post_row, post16 + static_cast<int64_t>(row) * out, out);
    }
  }
}

// d_post becomes d(pre) in place and d_bias its column sums (added when accumulate); blocks of
// d(pre) are also rounded to bf16 into d_pre16 when given (float only). Threads split the columns
// into blocks: every column sums its rows in row order whatever the partition, so the bias
// gradient is the same for any thread count, and segments of up to kBlock columns keep the
// activation loop at full vector width.
template <class T>
void activation_bias_backward(const T* pre, const T* post, int batch, int out, Activation activation, T* d_post,
                              T* d_bias, bool accumulate, bf16* d_pre16) {
  const int64_t work = static_cast<int64_t>(batch) * out;
  constexpr int kBlock = 256;
  const int per_thread = (out + omp_get_max_threads() - 1) / omp_get_max_threads();
  const int block_width = std::clamp((per_thread + 15) / 16 * 16, 16, kBlock);
  const int blocks = (out + block_width - 1) / block_width;
#pragma omp parallel for schedule(static) if (work > 32768)
  for (int block = 0; block < blocks; ++block) {
    const int col_begin = block * block_width;
    const int width = std::min(out, col_begin + block_width) - col_begin;
    T sums[kBlock] = {};
    for (int row = 0; row < batch; ++row) {
      const int64_t offset = static_cast<int64_t>(row) * out + col_begin;
      activation_backward(activation, pre + offset, post + offset, d_post + offset, d_post + offset,
                          width);
      const T* d_pre = d_post + offset;
      for (int c = 0; c < width; ++c) sums[c] += d_pre[c];
      if constexpr (std::is_same_v<T, float>) {
        if (d_pre16 != nullptr) to_bf16_serial(d_pre, d_pre16 + offset, width);
      }
    }
    for (int c = 0; c < width; ++c)
      d_bias[col_begin + c] = (accumulate ? d_bias[col_begin + c] : T(0)) + sums[c];
  }
}

}  // namespace

template <class T>
void linear_forward(const T* x, const T* weight, const T* bias, int batch, int in, int out,
                    Activation activation, T* pre, T* post) {
  gemm(Trans::No, Trans::No, batch, out, in, T(1), x, in, weight, out, T(0), pre, out);
  bias_activation_forward(bias, batch, out, activation, pre, post, nullptr);
}

template <class T>
void linear_backward(const T* x, const T* weight, const T* pre, const T* post, int batch, int in,
                     int out, Activation activation, T* d_post, T* d_weight, T* d_bias, T* d_x,
                     bool accumulate) {
  activation_bias_backward(pre, post, batch, out, activation, d_post, d_bias, accumulate, nullptr);
  gemm(Trans::Yes, Trans::No, in, out, batch, T(1), x, in, d_post, out, accumulate ? T(1) : T(0),
       d_weight, out);
  if (d_x != nullptr)
    gemm(Trans::No, Trans::Yes, batch, in, out, T(1), d_post, out, weight, out, T(0), d_x, in);
}

void linear_forward_bf16(const bf16* x16, const bf16* weight16, const float* bias, int batch,
                         int in, int out, Activation activation, float* pre, float* post,
                         bf16* post16) {
  gemm_bf16(Trans::No, Trans::No, batch, out, in, x16, in, weight16, out, false, pre, out);
  bias_activation_forward(bias, batch, out, activation, pre, post, post16);
}

void linear_backward_bf16(const bf16* x16, const bf16* weight16, const float* pre,
                          const float* post, int batch, int in, int out, Activation activation,
                          float* d_post, bf16* d_pre16, float* d_weight, float* d_bias, float* d_x,
                          bool accumulate) {
  activation_bias_backward(pre, post, batch, out, activation, d_post, d_bias, accumulate, d_pre16);
  gemm_bf16(Trans::Yes, Trans::No, in, out, batch, x16, in, d_pre16, out, accumulate, d_weight,
            out);
  if (d_x != nullptr)
    gemm_bf16(Trans::No, Trans::Yes, batch, in, out, d_pre16, out, weight16, out, false, d_x, in);
}

template void linear_forward<float>(const float*, const float*, const float*, int, int, int,
                                    Activation, float*, float*);
template void linear_forward<double>(const double*, const double*, const double*, int, int, int,
                                     Activation, double*, double*);
template void linear_backward<float>(const float*, const float*, const float*, const float*, int,
                                     int, int, Activation, float*, float*, float*, float*, bool);
template void linear_backward<double>(const double*, const double*, const double*, const double*,
                                      int, int, int, Activation, double*, double*, double*, double*,
                                      bool);

}  // namespace mpyr::nn
