// npy_bytes and NpzWriter.
#include "nn/npz_writer.hpp"

#include <bit>
#include <stdexcept>

namespace mpyr::nn {
namespace {

static_assert(std::endian::native == std::endian::little, "npy data is written as in memory");

int64_t element_count(const std::string& key, const std::vector<int64_t>& shape, size_t size) {
  int64_t count = 1;
  for (int64_t dim : shape) {
    if (dim < 0) throw std::invalid_argument("NpzWriter: " + key + " has a negative dimension");
    count *= dim;
  }
  if (count != static_cast<int64_t>(size))
    throw std::invalid_argument("NpzWriter: " + key + " has " + std::to_string(size) +
                                " elements for a shape of " + std::to_string(count));
  return count;
}

template <class T>
std::string_view as_bytes(std::span<const T> data) {
  return {reinterpret_cast<const char*>(data.data()), data.size_bytes()};
}

}  // namespace

std::string npy_bytes(std::string_view descr, const std::vector<int64_t>& shape,
                      std::string_view data) {
  std::string header = "{'descr': '" + std::string(descr) + "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < shape.size(); ++i) header += (i ? ", " : "") + std::to_string(shape[i]);
  header += shape.size() == 1 ? ",), }" : "), }";
  // magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple of 64
  // and closed by a newline.
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  if (header.size() > 65535) throw std::length_error("npy_bytes: header over 65535 bytes");
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  out += header;
  out.append(data);
  return out;
}

void NpzWriter::add(const std::string& key, const std::vector<int64_t>& shape,
                    std::span<const float> data) {
  element_count(key, shape, data.size());
  zip_.add(key + ".npy", npy_bytes("<f4", shape, as_bytes(data)));
}

void NpzWriter::add(const std::string& key, const std::vector<int64_t>& shape,
                    std::span<const int64_t> data) {
  element_count(key, shape, data.size());
  zip_.add(key + ".npy", npy_bytes("<i8", shape, as_bytes(data)));
}

}  // namespace mpyr::nn
