// OnnxGraph building and its ModelProto encoding.
#include "nn/onnx_model.hpp"

#include <bit>
#include <stdexcept>

#include "nn/binary_file.hpp"
#include "nn/protobuf_writer.hpp"

namespace mpyr::nn {
namespace {

static_assert(std::endian::native == std::endian::little, "raw_data is written as in memory");

constexpr int64_t kIrVersion = 7;  // ONNX 1.7 / 1.8: opset 13 needs IR version 7 or later

template <class T>
OnnxTensor make_tensor(std::string name, OnnxType type, std::vector<int64_t> dims,
                       std::span<const T> values) {
  int64_t count = 1;
  for (int64_t d : dims) count *= d;
  if (count != static_cast<int64_t>(values.size()))
    throw std::invalid_argument("OnnxTensor " + name + ": " + std::to_string(values.size()) +
                                " values for " + std::to_string(count) + " elements");
  OnnxTensor tensor{std::move(name), type, std::move(dims), {}};
  tensor.raw.assign(reinterpret_cast<const char*>(values.data()), values.size_bytes());
  return tensor;
}

ProtoWriter tensor_proto(const OnnxTensor& tensor) {
  ProtoWriter out;
  for (int64_t d : tensor.dims) out.varint(1, d);
  out.varint(2, static_cast<int32_t>(tensor.type));
  out.bytes(8, tensor.name);
  out.bytes(9, tensor.raw);
  return out;
}

ProtoWriter attribute_proto(const OnnxAttribute& attribute) {
  constexpr int kFloat = 1, kInt = 2, kInts = 7;  // AttributeProto.AttributeType
  ProtoWriter out;
  out.bytes(1, attribute.name);
  switch (attribute.kind) {
    case OnnxAttribute::Kind::Int:
      out.varint(3, attribute.i);
      out.varint(20, kInt);
      break;
    case OnnxAttribute::Kind::Float:
      out.float32(2, attribute.f);
      out.varint(20, kFloat);
      break;
    case OnnxAttribute::Kind::Ints:
      for (int64_t v : attribute.ints) out.varint(8, v);
      out.varint(20, kInts);
      break;
  }
  return out;
}

ProtoWriter node_proto(const OnnxNode& node) {
  ProtoWriter out;
  for (const std::string& input : node.inputs) out.bytes(1, input);
  for (const std::string& output : node.outputs) out.bytes(2, output);
  out.bytes(3, node.name);
  out.bytes(4, node.op_type);
  for (const OnnxAttribute& attribute : node.attributes) out.message(5, attribute_proto(attribute));
  return out;
}

ProtoWriter value_info_proto(const OnnxValue& value) {
  ProtoWriter shape;
  for (int64_t d : value.dims) {
    ProtoWriter dim;
    if (d == kOnnxBatch)
      dim.bytes(2, "batch");
    else
      dim.varint(1, d);
    shape.message(1, dim);
  }
  ProtoWriter tensor_type;
  tensor_type.varint(1, static_cast<int32_t>(value.type));
  tensor_type.message(2, shape);
  ProtoWriter type;
  type.message(1, tensor_type);
  ProtoWriter out;
  out.bytes(1, value.name);
  out.message(2, type);
  if (!value.doc.empty()) out.bytes(3, value.doc);
  return out;
}

ProtoWriter graph_proto(const OnnxGraph& graph) {
  ProtoWriter out;
  for (const OnnxNode& node : graph.nodes) out.message(1, node_proto(node));
  out.bytes(2, graph.name);
  for (const OnnxTensor& tensor : graph.initializers) out.message(5, tensor_proto(tensor));
  if (!graph.doc.empty()) out.bytes(10, graph.doc);
  for (const OnnxValue& value : graph.inputs) out.message(11, value_info_proto(value));
  for (const OnnxValue& value : graph.outputs) out.message(12, value_info_proto(value));
  return out;
}

}  // namespace

OnnxTensor OnnxTensor::floats(std::string name, std::vector<int64_t> dims,
                              std::span<const float> values) {
  return make_tensor(std::move(name), OnnxType::Float, std::move(dims), values);
}

OnnxTensor OnnxTensor::int64s(std::string name, std::vector<int64_t> dims,
                              std::span<const int64_t> values) {
  return make_tensor(std::move(name), OnnxType::Int64, std::move(dims), values);
}

OnnxAttribute OnnxAttribute::integer(std::string name, int64_t value) {
  OnnxAttribute a;
  a.kind = Kind::Int;
  a.name = std::move(name);
  a.i = value;
  return a;
}

OnnxAttribute OnnxAttribute::real(std::string name, float value) {
  OnnxAttribute a;
  a.kind = Kind::Float;
  a.name = std::move(name);
  a.f = value;
  return a;
}

OnnxAttribute OnnxAttribute::integers(std::string name, std::vector<int64_t> values) {
  OnnxAttribute a;
  a.kind = Kind::Ints;
  a.name = std::move(name);
  a.ints = std::move(values);
  return a;
}

std::string OnnxGraph::add(const std::string& op_type, std::vector<std::string> inputs,
                           std::vector<OnnxAttribute> attributes, std::string output) {
  const std::string node_name = op_type + "_" + std::to_string(nodes.size());
  if (output.empty()) output = node_name;
  nodes.push_back({op_type, node_name, std::move(inputs), {output}, std::move(attributes)});
  return output;
}

std::string OnnxGraph::constant(OnnxTensor tensor) {
  for (const OnnxTensor& existing : initializers)
    if (existing.name == tensor.name)
      throw std::invalid_argument("OnnxGraph " + name + ": initializer " + tensor.name + " twice");
  initializers.push_back(std::move(tensor));
  return initializers.back().name;
}

std::string onnx_model_bytes(const OnnxGraph& graph, const OnnxModelInfo& info) {
  ProtoWriter model;
  model.varint(1, kIrVersion);
  model.bytes(2, info.producer_name);
  if (!info.producer_version.empty()) model.bytes(3, info.producer_version);
  if (!info.doc.empty()) model.bytes(6, info.doc);
  model.message(7, graph_proto(graph));
  ProtoWriter opset;
  opset.bytes(1, "");  // the default domain, ai.onnx
  opset.varint(2, info.opset);
  model.message(8, opset);
  for (const auto& [key, value] : info.metadata) {
    ProtoWriter entry;
    entry.bytes(1, key);
    entry.bytes(2, value);
    model.message(14, entry);
  }
  return model.str();
}

void save_onnx_model(const std::filesystem::path& path, const OnnxGraph& graph,
                     const OnnxModelInfo& info) {
  write_binary_file(path, onnx_model_bytes(graph, info));
}

}  // namespace mpyr::nn
