// Mlp: layer bookkeeping around linear_forward / linear_backward; no math of its own.
#include "nn/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "nn/linear.hpp"
#include "nn/random.hpp"

namespace mpyr::nn {
namespace {

// Each tensor starts on a 64-byte line so GEMM sees aligned rows of the flat buffer.
int64_t round_up_16(int64_t count) { return (count + 15) / 16 * 16; }

}  // namespace

template <class T>
Mlp<T>::Mlp(MlpConfig config) : config_(std::move(config)) {
  if (config_.sizes.size() < 2)
    throw std::invalid_argument("MlpConfig.sizes needs an input and an output size, got " +
                                std::to_string(config_.sizes.size()) + " entries");
  for (size_t i = 0; i < config_.sizes.size(); ++i) {
    if (config_.sizes[i] <= 0)
      throw std::invalid_argument("MlpConfig.sizes[" + std::to_string(i) +
                                  "] must be positive, got " + std::to_string(config_.sizes[i]));
  }
  int64_t offset = 0;
  for (int layer = 0; layer < num_layers(); ++layer) {
    weight_offset_.push_back(offset);
    offset += round_up_16(static_cast<int64_t>(layer_in(layer)) * layer_out(layer));
    bias_offset_.push_back(offset);
    offset += round_up_16(layer_out(layer));
  }
  parameters_.assign(static_cast<size_t>(offset), T(0));
  gradients_.assign(static_cast<size_t>(offset), T(0));
  pre_.resize(static_cast<size_t>(num_layers()));
  post_.resize(static_cast<size_t>(num_layers()));
}

template <class T>
void Mlp<T>::init(uint64_t seed) {
  for (int layer = 0; layer < num_layers(); ++layer) {
    Random random(seed, static_cast<uint64_t>(layer));
    const double bound = 1.0 / std::sqrt(static_cast<double>(layer_in(layer)));
    T* w = weight(layer);
    for (int64_t i = 0; i < static_cast<int64_t>(layer_in(layer)) * layer_out(layer); ++i)
      w[i] = static_cast<T>(random.uniform(-bound, bound));
    T* b = bias(layer);
    for (int i = 0; i < layer_out(layer); ++i) b[i] = static_cast<T>(random.uniform(-bound, bound));
  }
}

template <class T>
void Mlp<T>::reserve(int max_batch) {
  if (max_batch <= capacity_) return;
  int widest = input_size();
  for (int layer = 0; layer < num_layers(); ++layer) {
    pre_[static_cast<size_t>(layer)].resize(max_batch, layer_out(layer));
    if (layer_activation(layer) != Activation::Identity)
      post_[static_cast<size_t>(layer)].resize(max_batch, layer_out(layer));
    widest = std::max(widest, layer_out(layer));
  }
  grad_a_.resize(max_batch, widest);
  grad_b_.resize(max_batch, widest);
  capacity_ = max_batch;
  reserve_bf16();
}

template <class T>
void Mlp<T>::reserve_bf16() {
  if (precision_ != MatmulPrecision::BF16) return;
  weights16_.resize(parameters_.size());
  inputs16_.resize(static_cast<size_t>(num_layers()));
  int widest = 0;
  for (int layer = 0; layer < num_layers(); ++layer) {
    inputs16_[static_cast<size_t>(layer)].resize(static_cast<size_t>(capacity_) *
                                                 static_cast<size_t>(layer_in(layer)));
    widest = std::max(widest, layer_out(layer));
  }
  grad16_.resize(static_cast<size_t>(capacity_) * static_cast<size_t>(widest));
}

template <class T>
void Mlp<T>::set_matmul_precision(MatmulPrecision precision) {
  if (precision == MatmulPrecision::BF16) {
    if constexpr (!std::is_same_v<T, float>)
      throw std::invalid_argument("Mlp::set_matmul_precision: BF16 is for Mlp<float> only");
    if (!bf16_gemm_available())
      throw std::runtime_error(
          "Mlp::set_matmul_precision: BF16 needs oneDNN with a native bf16 matmul (AMX or "
          "AVX512-BF16) on this CPU");
  }
  if (precision != precision_) backward_ready_ = false;
  precision_ = precision;
  reserve_bf16();
}

template <class T>
const T* Mlp<T>::forward(const T* input, int batch) {
  return run_forward(input, batch, true);
}

template <class T>
const T* Mlp<T>::infer(const T* input, int batch) {
  return run_forward(input, batch, false);
}

template <class T>
const T* Mlp<T>::run_forward(const T* input, int batch, bool keep_pre_activations) {
  if (batch < 0) throw std::invalid_argument("Mlp::forward: negative batch");
  reserve(batch);
  input_ = input;
  batch_ = batch;
  backward_ready_ = keep_pre_activations;
  if constexpr (std::is_same_v<T, float>) {
    if (precision_ == MatmulPrecision::BF16) {
      for (int layer = 0; layer < num_layers(); ++layer)
        to_bf16(weight(layer), weights16_.data() + weight_offset_[static_cast<size_t>(layer)],
                static_cast<int64_t>(layer_in(layer)) * layer_out(layer));
      to_bf16(input, inputs16_[0].data(), static_cast<int64_t>(batch) * input_size());
      const float* x = input;
      for (int layer = 0; layer < num_layers(); ++layer) {
        const size_t l = static_cast<size_t>(layer);
        const Activation activation = layer_activation(layer);
        float* pre = pre_[l].data();
        float* post =
            activation == Activation::Identity || !keep_pre_activations ? pre : post_[l].data();
        bf16* next16 = layer + 1 < num_layers() ? inputs16_[l + 1].data() : nullptr;
        linear_forward_bf16(inputs16_[l].data(), weights16_.data() + weight_offset_[l], bias(layer),
                            batch, layer_in(layer), layer_out(layer), activation, pre, post,
                            next16);
        x = post;
      }
      return x;
    }
  }
  const T* x = input;
  for (int layer = 0; layer < num_layers(); ++layer) {
    const size_t l = static_cast<size_t>(layer);
    const Activation activation = layer_activation(layer);
    T* pre = pre_[l].data();
    T* post = activation == Activation::Identity || !keep_pre_activations ? pre : post_[l].data();
    linear_forward(x, weight(layer), bias(layer), batch, layer_in(layer), layer_out(layer),
                   activation, pre, post);
    x = post;
  }
  return x;
}

template <class T>
void Mlp<T>::backward(const T* d_output, T* d_input, bool accumulate) {
  if (!backward_ready_)
    throw std::logic_error("Mlp::backward needs a forward() first (infer() keeps no activations)");
  const int64_t out_count = static_cast<int64_t>(batch_) * output_size();
  // linear_backward turns d(post) into d(pre) in place, so the caller's array is copied first.
  T* d_current = grad_a_.data();
  T* d_other = grad_b_.data();
  std::copy(d_output, d_output + out_count, d_current);
  for (int layer = num_layers() - 1; layer >= 0; --layer) {
    const size_t l = static_cast<size_t>(layer);
    const Activation activation = layer_activation(layer);
    const T* x = layer == 0
                     ? input_
                     : (layer_activation(layer - 1) == Activation::Identity ? pre_[l - 1].data()
                                                                            : post_[l - 1].data());
    const T* pre = pre_[l].data();
    const T* post = activation == Activation::Identity ? pre : post_[l].data();
    T* d_x = layer == 0 ? d_input : d_other;
    if constexpr (std::is_same_v<T, float>) {
      if (precision_ == MatmulPrecision::BF16) {
        linear_backward_bf16(inputs16_[l].data(), weights16_.data() + weight_offset_[l], pre, post,
                             batch_, layer_in(layer), layer_out(layer), activation, d_current,
                             grad16_.data(), weight_grad(layer), bias_grad(layer), d_x, accumulate);
        std::swap(d_current, d_other);
        continue;
      }
    }
    linear_backward(x, weight(layer), pre, post, batch_, layer_in(layer), layer_out(layer),
                    activation, d_current, weight_grad(layer), bias_grad(layer), d_x, accumulate);
    std::swap(d_current, d_other);
  }
}

template <class T>
void Mlp<T>::zero_grad() {
  std::fill(gradients_.begin(), gradients_.end(), T(0));
}

template <class T>
double Mlp<T>::forward_flops(int batch) const {
  double flops = 0.0;
  for (int layer = 0; layer < num_layers(); ++layer)
    flops += 2.0 * batch * layer_in(layer) * layer_out(layer);
  return flops;
}

template <class T>
double Mlp<T>::backward_flops(int batch, bool input_gradient) const {
  double flops = 0.0;
  for (int layer = 0; layer < num_layers(); ++layer) {
    const double layer_flops = 2.0 * batch * layer_in(layer) * layer_out(layer);
    flops += layer_flops;                                   // dW
    if (layer > 0 || input_gradient) flops += layer_flops;  // dx
  }
  return flops;
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace mpyr::nn
