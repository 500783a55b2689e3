// Fully connected layer y = f(x W + b) with W stored [in, out] row-major, fused with its
// activation so the bias add and f touch each output row once while it is in cache.
#pragma once

#include <cstdint>

#include "nn/activation.hpp"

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

}  // namespace mpyr::nn
