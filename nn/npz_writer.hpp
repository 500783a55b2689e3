// NumPy .npz archives of float32 and int64 arrays, as np.load reads them: each array is a member
// "<key>.npy" in NumPy's format 1.0 (magic, header dictionary padded to 64 bytes, little-endian
// data in C order), stored uncompressed in a zip (nn/zip_writer.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nn/zip_writer.hpp"

namespace mpyr::nn {

// The .npy bytes of one array; descr is NumPy's dtype string ("<f4", "<i8"), data holds
// product(shape) elements of that type.
std::string npy_bytes(std::string_view descr, const std::vector<int64_t>& shape,
                      std::string_view data);

class NpzWriter {
 public:
  // data.size() must equal the product of shape (std::invalid_argument otherwise); keys unique.
  void add(const std::string& key, const std::vector<int64_t>& shape, std::span<const float> data);
  void add(const std::string& key, const std::vector<int64_t>& shape,
           std::span<const int64_t> data);
  void save(const std::filesystem::path& path) const { zip_.save(path); }

 private:
  ZipWriter zip_;
};

}  // namespace mpyr::nn
