// Protocol-buffer messages encoded by hand, enough for ONNX files (nn/onnx_model.hpp) without a
// protobuf library. The wire format: each field is a key varint (field number << 3 | wire type)
// then its value: wire type 0 a base-128 varint (int32, int64, enums; negative values as their
// 64-bit two's complement, ten bytes), 2 a varint length then the bytes (strings, bytes,
// embedded messages), 5 four little-endian bytes (float). Repeated scalars are written one key
// per element (proto2's unpacked form, which every parser accepts).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace mpyr::nn {

class ProtoWriter {
 public:
  void varint(int field, int64_t value);
  void float32(int field, float value);
  void bytes(int field, std::string_view value);  // strings and raw bytes alike
  void message(int field, const ProtoWriter& message) { bytes(field, message.str()); }

  const std::string& str() const { return out_; }

 private:
  void raw_varint(uint64_t value);
  std::string out_;
};

}  // namespace mpyr::nn
