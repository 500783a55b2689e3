// Element-wise activations (Identity, ReLU, SiLU, ELU with alpha 1, Tanh): forward over a
// pre-activation array and backward to d(pre) from d(post), for float and double.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace mpyr::nn {

enum class Activation : uint8_t { Identity, ReLU, SiLU, ELU, Tanh };

std::string_view activation_name(Activation activation);
std::optional<Activation> parse_activation(std::string_view name);

// post[i] = f(pre[i]); post may alias pre.
template <class T>
void activation_forward(Activation activation, const T* pre, T* post, int64_t count);

// d_pre[i] = d_post[i] * f'(pre[i]); post is f(pre) from the forward pass (Tanh and ELU reuse it).
// d_pre may alias d_post.
template <class T>
void activation_backward(Activation activation, const T* pre, const T* post, const T* d_post,
                         T* d_pre, int64_t count);

}  // namespace mpyr::nn
