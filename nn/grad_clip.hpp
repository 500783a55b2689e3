// Global gradient-norm clipping over several gradient buffers (PPO's grad-norm 50), computed as
// one L2 norm across all of them, as torch.nn.utils.clip_grad_norm_ does.
#pragma once

#include <initializer_list>
#include <span>

namespace mpyr::nn {

// Returns the norm before clipping; scales every buffer by max_norm / (norm + 1e-6) when that
// factor is below 1.
template <class T>
double clip_grad_norm(std::initializer_list<std::span<T>> gradients, double max_norm);

template <class T>
double global_grad_norm(std::initializer_list<std::span<const T>> gradients);

}  // namespace mpyr::nn
