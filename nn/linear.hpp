// Fully connected layer y = f(x W + b) with W stored [in, out] row-major, fused with its
// activation so the bias add and f touch each output row once while it is in cache.
#pragma once

#include <cstdint>

#include "nn/activation.hpp"
#include "nn/gemm_bf16.hpp"

namespace mpyr::nn {

// x: [batch, in], weight: [in, out], bias: [out]; writes pre = x W + b and post = f(pre)
// (post may equal pre for Identity).
template <class T>
void linear_forward(const T* x, const T* weight, const T* bias, int batch, int in, int out,
                    Activation activation, T* pre, T* post);

// Given d_post = dL/d(post), overwrites d_post with dL/d(pre), adds dL/dW into d_weight and
// dL/db into d_bias (or overwrites them when accumulate is false, which saves zeroing them
// first), and writes dL/dx into d_x unless d_x is null (the network input rarely needs one).
template <class T>
void linear_backward(const T* x, const T* weight, const T* pre, const T* post, int batch, int in,
                     int out, Activation activation, T* d_post, T* d_weight, T* d_bias, T* d_x,
                     bool accumulate = true);

// MatmulPrecision::BF16 variants (float only): the same layer with its GEMMs on bf16 operands,
// accumulated and written in fp32 (nn::gemm_bf16); bias, activation and every output stay fp32.
// x16 is the layer input and weight16 the weight [in, out], both already in bf16. The forward
// also writes bf16(post) to post16 unless it is null (the next layer's GEMM operand).
void linear_forward_bf16(const bf16* x16, const bf16* weight16, const float* bias, int batch,
                         int in, int out, Activation activation, float* pre, float* post,
                         bf16* post16);
// As linear_backward; d_pre16 is a [batch, out] workspace that receives bf16(dL/d(pre)), the
// operand of the dW and dx GEMMs.
void linear_backward_bf16(const bf16* x16, const bf16* weight16, const float* pre,
                          const float* post, int batch, int in, int out, Activation activation,
                          float* d_post, bf16* d_pre16, float* d_weight, float* d_bias, float* d_x,
                          bool accumulate = true);

}  // namespace mpyr::nn
