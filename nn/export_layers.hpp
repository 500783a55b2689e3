// nn layers in the export formats, ONNX graphs (nn/onnx_model.hpp) and PyTorch state dicts
// (nn/torch_state_dict.hpp), under the same tensor names so both files hold the same numbers:
//   RunningNormalizer under prefix p: p + "scale" [dim], p + "shift" [dim] (float32, exactly
//     the affine map normalize() uses), the clip a graph constant (p + "clip_min", "clip_max")
//     and, in PyTorch, a constructor argument;
//     y = clamp(x * scale + shift, -clip, clip)      ONNX: Mul, Add, Clip
//   Mlp under prefix p, layer l: p + "layers.<l>.weight" [out, in] (nn.Linear's layout, our
//     [in, out] transposed) and p + "layers.<l>.bias" [out];
//     h_(l+1) = f_l(h_l W_l^T + b_l)                  ONNX: Gemm (transB = 1), then f_l
//   activations: identity (no node), relu (Relu), elu (Elu, alpha 1), tanh (Tanh),
//     silu x * sigmoid(x) (Sigmoid, Mul: opset 13 has no SiLU).
// Each add_* returns the name of its output, `output` when given.
#pragma once

#include <string>
#include <vector>

#include "nn/activation.hpp"
#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"
#include "nn/onnx_model.hpp"
#include "nn/torch_state_dict.hpp"

namespace mpyr::nn {

std::string add_onnx_activation(OnnxGraph& graph, Activation activation, const std::string& input,
                                const std::string& output);
std::string add_onnx_normalizer(OnnxGraph& graph, const RunningNormalizer& normalizer,
                                const std::string& prefix, const std::string& input,
                                const std::string& output = {});
std::string add_onnx_mlp(OnnxGraph& graph, const Mlp<float>& mlp, const std::string& prefix,
                         const std::string& input, const std::string& output = {});

void append_state_dict(std::vector<StateDictTensor>& out, const RunningNormalizer& normalizer,
                       const std::string& prefix);
void append_state_dict(std::vector<StateDictTensor>& out, const Mlp<float>& mlp,
                       const std::string& prefix);

}  // namespace mpyr::nn
