// ONNX models written without the ONNX or protobuf libraries: a graph of nodes, initializers and
// typed inputs / outputs, serialised as onnx.proto's ModelProto (IR version 7, the default
// opset 13) through nn/protobuf_writer.hpp. Field numbers are onnx.proto's:
//   ModelProto      ir_version 1, producer_name 2, producer_version 3, doc_string 6, graph 7,
//                   opset_import 8 (OperatorSetIdProto: domain 1, version 2), metadata_props 14
//                   (StringStringEntryProto: key 1, value 2)
//   GraphProto      node 1, name 2, initializer 5, doc_string 10, input 11, output 12
//   NodeProto       input 1, output 2, name 3, op_type 4, attribute 5
//   AttributeProto  name 1, f 2, i 3, ints 8, type 20 (FLOAT 1, INT 2, INTS 7)
//   TensorProto     dims 1, data_type 2, name 8, raw_data 9 (little-endian)
//   ValueInfoProto  name 1, type 2, doc_string 3; TypeProto tensor_type 1; TypeProto.Tensor
//                   elem_type 1, shape 2; TensorShapeProto dim 1; Dimension dim_value 1,
//                   dim_param 2
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace mpyr::nn {

// TensorProto.DataType codes of the element types used here.
enum class OnnxType : int32_t { Float = 1, Int64 = 7, Bool = 9 };

// A dimension of kOnnxBatch in an OnnxValue is the dynamic batch dimension, named "batch".
inline constexpr int64_t kOnnxBatch = -1;

struct OnnxTensor {
  std::string name;
  OnnxType type = OnnxType::Float;
  std::vector<int64_t> dims;  // empty: a scalar
  std::string raw;            // product(dims) elements, little-endian

  static OnnxTensor floats(std::string name, std::vector<int64_t> dims,
                           std::span<const float> values);
  static OnnxTensor int64s(std::string name, std::vector<int64_t> dims,
                           std::span<const int64_t> values);
};

struct OnnxAttribute {
  enum class Kind { Int, Float, Ints } kind = Kind::Int;
  std::string name;
  int64_t i = 0;
  float f = 0.0f;
  std::vector<int64_t> ints;

  static OnnxAttribute integer(std::string name, int64_t value);
  static OnnxAttribute real(std::string name, float value);
  static OnnxAttribute integers(std::string name, std::vector<int64_t> values);
};

struct OnnxNode {
  std::string op_type;
  std::string name;
  std::vector<std::string> inputs, outputs;
  std::vector<OnnxAttribute> attributes;
};

// A graph input or output: its element type and dims (kOnnxBatch for the batch dimension).
struct OnnxValue {
  std::string name;
  OnnxType type = OnnxType::Float;
  std::vector<int64_t> dims;
  std::string doc;
};

struct OnnxGraph {
  std::string name;
  std::string doc;
  std::vector<OnnxNode> nodes;
  std::vector<OnnxTensor> initializers;
  std::vector<OnnxValue> inputs, outputs;

  // Appends a node with one output, named `output` (or "<op_type>_<k>" when empty), and returns
  // that name. Nodes must be added in an order where every input is already defined.
  std::string add(const std::string& op_type, std::vector<std::string> inputs,
                  std::vector<OnnxAttribute> attributes = {}, std::string output = {});
  // Adds an initializer and returns its name.
  std::string constant(OnnxTensor tensor);
};

struct OnnxModelInfo {
  std::string producer_name = "mpyr";
  std::string producer_version;
  std::string doc;
  std::vector<std::pair<std::string, std::string>> metadata;  // metadata_props
  int64_t opset = 13;
};

std::string onnx_model_bytes(const OnnxGraph& graph, const OnnxModelInfo& info);
void save_onnx_model(const std::filesystem::path& path, const OnnxGraph& graph,
                     const OnnxModelInfo& info);

}  // namespace mpyr::nn
