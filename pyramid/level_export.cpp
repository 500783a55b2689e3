// Signatures, ONNX graphs and state dicts of a level's encoder, prior and decoder.
#include "pyramid/level_export.hpp"

#include <numeric>
#include <sstream>
#include <stdexcept>

#include "nn/export_layers.hpp"

namespace mpyr::pyramid {
namespace {

using nn::OnnxAttribute;
using nn::OnnxTensor;

constexpr const char* kNormalizer = "normalizer.";
constexpr const char* kMlp = "mlp.";

NetworkPort proprio_port(const LevelSpec& spec) {
  return {"proprio", false, spec.proprio_dim,
          "raw proprioception s^p: the first " + std::to_string(spec.proprio_dim) +
              " columns of the tracking observation (humanoid/tracking.hpp)"};
}

// "q2(z | s^p, goal)" and the like (appends rather than operator+, which trips GCC 12's
// -Wrestrict false positive on short literals).
std::string distribution(const char* letter, int level, const char* arguments) {
  std::string text(letter);
  text.append(std::to_string(level)).append(arguments);
  return text;
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::vector<NetworkPort> gaussian_ports(const LevelSpec& spec, const std::string& of) {
  return {{"mean", false, spec.latent_dim, "mean of " + of},
          {"log_std", false, spec.latent_dim,
           "log standard deviation of " + of + ": 0.5 * log-variance clamped to [" +
               number(spec.logvar_min) + ", " + number(spec.logvar_max) + "]"}};
}

std::string output_name(const LevelSpec& spec) {
  return spec.level == 1 ? "action" : "child_latent";
}

std::string scalar(nn::OnnxGraph& graph, const std::string& name, float value) {
  return graph.constant(OnnxTensor::floats(name, {}, std::span<const float>(&value, 1)));
}

std::string int64s(nn::OnnxGraph& graph, const std::string& name, std::vector<int64_t> values) {
  return graph.constant(OnnxTensor::int64s(name, {static_cast<int64_t>(values.size())}, values));
}

// heads [B, 2 d] -> outputs "mean" = heads[:, :d] and
// "log_std" = 0.5 clamp(heads[:, d:], logvar_min, logvar_max) (split_gaussian_head).
void add_gaussian_head(nn::OnnxGraph& graph, const LevelSpec& spec, const std::string& heads) {
  const int64_t d = spec.latent_dim;
  const std::string axes = int64s(graph, "head.axes", {1});
  const std::string mean_start = int64s(graph, "head.mean_start", {0});
  const std::string mean_end = int64s(graph, "head.mean_end", {d});
  const std::string logvar_start = int64s(graph, "head.logvar_start", {d});
  const std::string logvar_end = int64s(graph, "head.logvar_end", {2 * d});
  const std::string low = scalar(graph, "head.logvar_min", static_cast<float>(spec.logvar_min));
  const std::string high = scalar(graph, "head.logvar_max", static_cast<float>(spec.logvar_max));
  graph.add("Slice", {heads, mean_start, mean_end, axes}, {}, "mean");
  const std::string log_variance =
      graph.add("Slice", {heads, logvar_start, logvar_end, axes}, {}, "log_variance");
  const std::string clamped = graph.add("Clip", {log_variance, low, high});
  graph.add("Mul", {clamped, scalar(graph, "head.half", 0.5f)}, {}, "log_std");
}

// phase int64 [B] -> one_hot [B, M] float: Equal(phase[:, None], [0, ..., M - 1]) cast to float.
std::string add_one_hot(nn::OnnxGraph& graph, const std::string& phase, int phases) {
  std::vector<int64_t> values(static_cast<size_t>(phases));
  std::iota(values.begin(), values.end(), 0);
  const std::string column = graph.add("Unsqueeze", {phase, int64s(graph, "phase.axes", {1})});
  const std::string equal = graph.add("Equal", {column, int64s(graph, "phase.values", values)});
  return graph.add("Cast", {equal},
                   {OnnxAttribute::integer("to", static_cast<int64_t>(nn::OnnxType::Float))},
                   "phase_one_hot");
}

nn::OnnxValue graph_value(const NetworkPort& port) {
  nn::OnnxValue value{port.name,
                      port.integer ? nn::OnnxType::Int64 : nn::OnnxType::Float,
                      {nn::kOnnxBatch},
                      port.doc};
  if (port.width > 0) value.dims.push_back(port.width);
  return value;
}

}  // namespace

std::string_view network_kind_name(LevelNetwork kind) {
  switch (kind) {
    case LevelNetwork::Encoder:
      return "encoder";
    case LevelNetwork::Prior:
      return "prior";
    case LevelNetwork::Decoder:
      return "decoder";
  }
  return "unknown";
}

std::string network_name(int level, LevelNetwork kind) {
  return "level" + std::to_string(level) + "_" + std::string(network_kind_name(kind));
}

NetworkSignature network_signature(const LatentLevel& level, LevelNetwork kind) {
  const LevelSpec& spec = level.spec();
  NetworkSignature signature{network_name(spec.level, kind), spec.level, kind, {}, {}};
  switch (kind) {
    case LevelNetwork::Encoder: {
      std::string offsets;
      for (int offset : spec.goal_offsets)
        offsets += (offsets.empty() ? "" : ", ") + std::to_string(offset);
      signature.inputs = {
          proprio_port(spec),
          {"goal", false, spec.goal_dim,
           "raw goal: the reference observations (" + std::to_string(kReferenceColumns) +
               " each) of the frames {" + offsets + "} control steps ahead"}};
      signature.outputs = gaussian_ports(spec, distribution("q", spec.level, "(z | s^p, goal)"));
      break;
    }
    case LevelNetwork::Prior:
      signature.inputs = {proprio_port(spec)};
      signature.outputs = gaussian_ports(spec, distribution("p", spec.level, "(z | s^p)"));
      break;
    case LevelNetwork::Decoder:
      signature.inputs = {{"latent", false, spec.latent_dim, "the level's latent z"},
                          proprio_port(spec)};
      if (spec.phases > 0)
        signature.inputs.push_back({"phase", true, 0,
                                    "child index j in [0, " + std::to_string(spec.phases) +
                                        ") within the block, one-hot encoded by the network"});
      signature.outputs = {{output_name(spec), false, spec.output_dim,
                            spec.level == 1
                                ? "PD action in the teacher's action space (rl/pd_action.hpp)"
                                : "latent of level " + std::to_string(spec.level - 1)}};
      break;
  }
  return signature;
}

const nn::Mlp<float>& network_mlp(const LatentLevel& level, LevelNetwork kind) {
  switch (kind) {
    case LevelNetwork::Encoder:
      return level.encoder();
    case LevelNetwork::Prior:
      return level.prior();
    case LevelNetwork::Decoder:
      return level.decoder();
  }
  throw std::invalid_argument("network_mlp: unknown network");
}

const nn::RunningNormalizer& network_normalizer(const LatentLevel& level, LevelNetwork kind) {
  return kind == LevelNetwork::Encoder ? level.normalizer() : level.proprio_normalizer();
}

nn::OnnxGraph network_onnx_graph(const LatentLevel& level, LevelNetwork kind) {
  const LevelSpec& spec = level.spec();
  const NetworkSignature signature = network_signature(level, kind);
  nn::OnnxGraph graph;
  graph.name = signature.name;
  for (const NetworkPort& port : signature.inputs) graph.inputs.push_back(graph_value(port));
  for (const NetworkPort& port : signature.outputs) graph.outputs.push_back(graph_value(port));
  const nn::RunningNormalizer& normalizer = network_normalizer(level, kind);
  const nn::Mlp<float>& mlp = network_mlp(level, kind);
  const OnnxAttribute columns = OnnxAttribute::integer("axis", 1);
  switch (kind) {
    case LevelNetwork::Encoder: {
      graph.doc = "pyramid level " + std::to_string(spec.level) +
                  " encoder: (proprio, goal) -> mean, log_std of its latent";
      const std::string input =
          graph.add("Concat", {"proprio", "goal"}, {columns}, "encoder_input");
      const std::string x =
          nn::add_onnx_normalizer(graph, normalizer, kNormalizer, input, "normalized");
      add_gaussian_head(graph, spec, nn::add_onnx_mlp(graph, mlp, kMlp, x, "heads"));
      break;
    }
    case LevelNetwork::Prior: {
      graph.doc = "pyramid level " + std::to_string(spec.level) +
                  " prior: proprio -> mean, log_std of its latent";
      const std::string x =
          nn::add_onnx_normalizer(graph, normalizer, kNormalizer, "proprio", "normalized");
      add_gaussian_head(graph, spec, nn::add_onnx_mlp(graph, mlp, kMlp, x, "heads"));
      break;
    }
    case LevelNetwork::Decoder: {
      graph.doc = "pyramid level " + std::to_string(spec.level) + " decoder: (latent, proprio" +
                  (spec.phases > 0 ? ", phase" : "") + ") -> " + output_name(spec);
      std::vector<std::string> parts = {
          "latent",
          nn::add_onnx_normalizer(graph, normalizer, kNormalizer, "proprio", "normalized")};
      if (spec.phases > 0) parts.push_back(add_one_hot(graph, "phase", spec.phases));
      const std::string input = graph.add("Concat", parts, {columns}, "decoder_input");
      nn::add_onnx_mlp(graph, mlp, kMlp, input, output_name(spec));
      break;
    }
  }
  return graph;
}

std::vector<nn::StateDictTensor> network_state_dict(const LatentLevel& level, LevelNetwork kind) {
  std::vector<nn::StateDictTensor> tensors;
  nn::append_state_dict(tensors, network_normalizer(level, kind), kNormalizer);
  nn::append_state_dict(tensors, network_mlp(level, kind), kMlp);
  return tensors;
}

}  // namespace mpyr::pyramid
