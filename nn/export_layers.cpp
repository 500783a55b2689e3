// Normaliser and MLP lowering to ONNX nodes and state-dict tensors.
#include "nn/export_layers.hpp"

#include <stdexcept>

namespace mpyr::nn {
namespace {

std::vector<float> transposed_weight(const Mlp<float>& mlp, int layer) {
  const int in = mlp.layer_in(layer), out = mlp.layer_out(layer);
  const float* weight = mlp.weight(layer);  // [in, out]
  std::vector<float> t(static_cast<size_t>(in) * static_cast<size_t>(out));
  for (int i = 0; i < in; ++i)
    for (int o = 0; o < out; ++o)
      t[static_cast<size_t>(o) * in + i] = weight[static_cast<size_t>(i) * out + o];
  return t;
}

std::string layer_name(const std::string& prefix, int layer) {
  return prefix + "layers." + std::to_string(layer);
}

}  // namespace

std::string add_onnx_activation(OnnxGraph& graph, Activation activation, const std::string& input,
                                const std::string& output) {
  switch (activation) {
    case Activation::Identity:
      return graph.add("Identity", {input}, {}, output);
    case Activation::ReLU:
      return graph.add("Relu", {input}, {}, output);
    case Activation::ELU:
      return graph.add("Elu", {input}, {OnnxAttribute::real("alpha", 1.0f)}, output);
    case Activation::Tanh:
      return graph.add("Tanh", {input}, {}, output);
    case Activation::SiLU:
      return graph.add("Mul", {input, graph.add("Sigmoid", {input})}, {}, output);
  }
  throw std::invalid_argument("add_onnx_activation: unknown activation");
}

std::string add_onnx_normalizer(OnnxGraph& graph, const RunningNormalizer& normalizer,
                                const std::string& prefix, const std::string& input,
                                const std::string& output) {
  const int64_t dim = normalizer.dim();
  const std::string scale =
      graph.constant(OnnxTensor::floats(prefix + "scale", {dim}, normalizer.scale()));
  const std::string shift =
      graph.constant(OnnxTensor::floats(prefix + "shift", {dim}, normalizer.shift()));
  const float low = -normalizer.clip(), high = normalizer.clip();
  const std::string clip_min =
      graph.constant(OnnxTensor::floats(prefix + "clip_min", {}, std::span<const float>(&low, 1)));
  const std::string clip_max =
      graph.constant(OnnxTensor::floats(prefix + "clip_max", {}, std::span<const float>(&high, 1)));
  const std::string scaled = graph.add("Mul", {input, scale});
  const std::string shifted = graph.add("Add", {scaled, shift});
  return graph.add("Clip", {shifted, clip_min, clip_max}, {}, output);
}

std::string add_onnx_mlp(OnnxGraph& graph, const Mlp<float>& mlp, const std::string& prefix,
                         const std::string& input, const std::string& output) {
  std::string x = input;
  for (int layer = 0; layer < mlp.num_layers(); ++layer) {
    const std::string name = layer_name(prefix, layer);
    const int64_t in = mlp.layer_in(layer), out = mlp.layer_out(layer);
    const std::vector<float> weight = transposed_weight(mlp, layer);
    const std::string w = graph.constant(OnnxTensor::floats(name + ".weight", {out, in}, weight));
    const std::string b = graph.constant(OnnxTensor::floats(
        name + ".bias", {out}, std::span<const float>(mlp.bias(layer), static_cast<size_t>(out))));
    const bool last = layer + 1 == mlp.num_layers();
    const Activation activation = last ? mlp.config().output : mlp.config().hidden;
    const std::string result = last ? output : std::string{};
    if (activation == Activation::Identity) {
      x = graph.add("Gemm", {x, w, b}, {OnnxAttribute::integer("transB", 1)}, result);
    } else {
      const std::string pre =
          graph.add("Gemm", {x, w, b}, {OnnxAttribute::integer("transB", 1)}, name + ".pre");
      x = add_onnx_activation(graph, activation, pre, result);
    }
  }
  return x;
}

void append_state_dict(std::vector<StateDictTensor>& out, const RunningNormalizer& normalizer,
                       const std::string& prefix) {
  const int64_t dim = normalizer.dim();
  out.push_back({prefix + "scale", {dim}, {normalizer.scale().begin(), normalizer.scale().end()}});
  out.push_back({prefix + "shift", {dim}, {normalizer.shift().begin(), normalizer.shift().end()}});
}

void append_state_dict(std::vector<StateDictTensor>& out, const Mlp<float>& mlp,
                       const std::string& prefix) {
  for (int layer = 0; layer < mlp.num_layers(); ++layer) {
    const std::string name = layer_name(prefix, layer);
    const int64_t in = mlp.layer_in(layer), out_size = mlp.layer_out(layer);
    out.push_back({name + ".weight", {out_size, in}, transposed_weight(mlp, layer)});
    const float* bias = mlp.bias(layer);
    out.push_back({name + ".bias", {out_size}, {bias, bias + out_size}});
  }
}

}  // namespace mpyr::nn
