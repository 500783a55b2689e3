// NumPy .npy arrays (format versions 1, 2 and 3): header dictionary, little-endian float32/float64
// data in C order, converted to double. Other dtypes, big-endian data and Fortran order are refused
// with a MotionFileError that says so.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mpyr::humanoid {

struct NpyArray {
  std::string descr;                // '<f4' or '<f8'
  std::vector<std::int64_t> shape;  // empty for a scalar (shape ())
  std::vector<double> data;         // C order

  std::size_t element_count() const { return data.size(); }
};

// `file` names the file in errors; `where` (e.g. "entry 'poses.npy'") prefixes each detail.
NpyArray parse_npy(std::span<const unsigned char> bytes, const std::string& file, const std::string& where = {},
                   std::uint64_t max_elements = 256'000'000);
NpyArray load_npy(const std::string& path);

}  // namespace mpyr::humanoid
