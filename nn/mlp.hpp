// Multi-layer perceptron built from a list of sizes, with explicit forward and backward in the
// style of llm.c: parameters and gradients live in one flat buffer each, activations in a
// workspace sized for the largest batch seen, so steady-state calls allocate nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nn/activation.hpp"
#include "nn/gemm_bf16.hpp"
#include "nn/tensor.hpp"

namespace mpyr::nn {

struct MlpConfig {
  std::vector<int> sizes;  // input, hidden..., output; at least two entries
  Activation hidden = Activation::SiLU;
  Activation output = Activation::Identity;
};

template <class T>
class Mlp {
 public:
  explicit Mlp(MlpConfig config);

  // PyTorch's default Linear init: weights and biases uniform in +-1/sqrt(fan_in), drawn from
  // counter-based streams keyed by (seed, layer), so the same seed gives the same network.
  void init(uint64_t seed);
  // Sizes the workspace for batches up to max_batch (forward would grow it on demand otherwise).
  void reserve(int max_batch);

  // input: [batch, input_size]; returns [batch, output_size], valid until the next forward.
  // input must stay alive and unchanged until backward.
  const T* forward(const T* input, int batch);
  // Forward for inference (rollouts, frozen decoders): activations overwrite their
  // pre-activations in place, one memory stream less per layer; backward is not allowed after it.
  const T* infer(const T* input, int batch);
  // d_output: [batch, output_size] for the batch of the last forward. Adds the parameter
  // gradients into gradients() (accumulate = false overwrites them instead, sparing a
  // zero_grad pass); writes dL/d(input) to d_input unless it is null.
  void backward(const T* d_output, T* d_input = nullptr, bool accumulate = true);
  void zero_grad();

  // GEMM precision of forward, infer and backward (docs/nn.md, "bf16 matmul mode"). F32, the
  // default, is the plain fp32 path. BF16 (Mlp<float> only) runs every GEMM on bf16 copies of
  // its operands with fp32 accumulation and outputs; parameters, gradients, biases, activations
  // and the optimiser stay fp32 (the weights are rounded to bf16 once per forward / infer, and
  // backward uses that copy). Results stay bit-identical run to run, across nn::set_num_threads
  // and per row across batch sizes, but differ from F32 by about bf16's rounding (2^-8
  // relative per operand). Throws std::invalid_argument for Mlp<double> and
  // std::runtime_error where bf16_gemm_available() is false. Takes effect at the next forward.
  void set_matmul_precision(MatmulPrecision precision);
  MatmulPrecision matmul_precision() const { return precision_; }

  int input_size() const { return config_.sizes.front(); }
  int output_size() const { return config_.sizes.back(); }
  int num_layers() const { return static_cast<int>(config_.sizes.size()) - 1; }
  int layer_in(int layer) const { return config_.sizes[static_cast<size_t>(layer)]; }
  int layer_out(int layer) const { return config_.sizes[static_cast<size_t>(layer) + 1]; }
  const MlpConfig& config() const { return config_; }

  std::span<T> parameters() { return {parameters_.data(), parameters_.size()}; }
  std::span<const T> parameters() const { return {parameters_.data(), parameters_.size()}; }
  std::span<T> gradients() { return {gradients_.data(), gradients_.size()}; }
  std::span<const T> gradients() const { return {gradients_.data(), gradients_.size()}; }
  // Views into parameters(): weight [in, out] and bias [out] of one layer.
  T* weight(int layer) { return parameters_.data() + weight_offset_[static_cast<size_t>(layer)]; }
  T* bias(int layer) { return parameters_.data() + bias_offset_[static_cast<size_t>(layer)]; }
  const T* weight(int layer) const {
    return parameters_.data() + weight_offset_[static_cast<size_t>(layer)];
  }
  const T* bias(int layer) const {
    return parameters_.data() + bias_offset_[static_cast<size_t>(layer)];
  }
  T* weight_grad(int layer) {
    return gradients_.data() + weight_offset_[static_cast<size_t>(layer)];
  }
  T* bias_grad(int layer) { return gradients_.data() + bias_offset_[static_cast<size_t>(layer)]; }

  // Multiply-add FLOPs (2 per MAC) of the GEMMs of one forward, and of one backward.
  double forward_flops(int batch) const;
  double backward_flops(int batch, bool input_gradient) const;

 private:
  Activation layer_activation(int layer) const {
    return layer + 1 == num_layers() ? config_.output : config_.hidden;
  }

  MlpConfig config_;
  AlignedVector<T> parameters_;
  AlignedVector<T> gradients_;
  std::vector<int64_t> weight_offset_;
  std::vector<int64_t> bias_offset_;
  // pre_[l] and post_[l] are layer l's pre- and post-activation; for Identity layers post_ is
  // unused and pre_ serves as both.
  std::vector<Tensor<T>> pre_;
  std::vector<Tensor<T>> post_;
  Tensor<T> grad_a_;  // ping-pong buffers for dL/d(activation) between layers
  Tensor<T> grad_b_;
  const T* run_forward(const T* input, int batch, bool keep_pre_activations);
  void reserve_bf16();

  // MatmulPrecision::BF16 workspaces (empty in F32): the weights in bf16 at the offsets of
  // parameters(), each layer's input in bf16, and one layer's dL/d(pre) in bf16.
  MatmulPrecision precision_ = MatmulPrecision::F32;
  AlignedVector<bf16> weights16_;
  std::vector<AlignedVector<bf16>> inputs16_;
  AlignedVector<bf16> grad16_;

  const T* input_ = nullptr;
  bool backward_ready_ = false;
  int batch_ = 0;
  int capacity_ = 0;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace mpyr::nn
