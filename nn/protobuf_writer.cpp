// ProtoWriter: keys, varints, fixed32 and length-delimited fields.
#include "nn/protobuf_writer.hpp"

#include <bit>

namespace mpyr::nn {
namespace {
constexpr int kVarint = 0, kLengthDelimited = 2, kFixed32 = 5;
}  // namespace

void ProtoWriter::raw_varint(uint64_t value) {
  while (value >= 0x80) {
    out_.push_back(static_cast<char>((value & 0x7f) | 0x80));
    value >>= 7;
  }
  out_.push_back(static_cast<char>(value));
}

void ProtoWriter::varint(int field, int64_t value) {
  raw_varint(static_cast<uint64_t>(field) << 3 | kVarint);
  raw_varint(static_cast<uint64_t>(value));
}

void ProtoWriter::float32(int field, float value) {
  raw_varint(static_cast<uint64_t>(field) << 3 | kFixed32);
  const uint32_t bits = std::bit_cast<uint32_t>(value);
  for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
}

void ProtoWriter::bytes(int field, std::string_view value) {
  raw_varint(static_cast<uint64_t>(field) << 3 | kLengthDelimited);
  raw_varint(value.size());
  out_.append(value);
}

}  // namespace mpyr::nn
