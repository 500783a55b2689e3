// Checkpoints: a versioned binary file of named tensors (dtype, shape, data), each with its own
// FNV-1a checksum and one over the whole file, written atomically (temp file, fsync, rename).
// Loading fails with an error naming the file and the tensor for truncated, corrupt or
// mismatched content. The layout is described in docs/nn.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpyr::nn {

enum class DType : uint32_t { Float32 = 1, Float64 = 2 };

struct CheckpointTensor {
  std::string name;
  DType dtype;
  std::vector<int64_t> shape;
  std::vector<std::byte> bytes;
};

// Thrown for every unreadable or mismatched checkpoint; the message names file and tensor.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Checkpoint {
 public:
  static constexpr uint32_t kVersion = 1;

  // Adds or replaces a tensor; data.size() must equal the product of shape.
  void put(const std::string& name, const std::vector<int64_t>& shape, std::span<const float> data);
  void put(const std::string& name, const std::vector<int64_t>& shape,
           std::span<const double> data);

  // Adds or replaces a copy of `tensor` (e.g. one of another checkpoint's tensors()).
  void put_tensor(const CheckpointTensor& tensor);

  bool contains(const std::string& name) const;
  const CheckpointTensor& at(const std::string& name) const;
  // Copies a tensor out after checking dtype and that its shape equals expected_shape.
  void get(const std::string& name, const std::vector<int64_t>& expected_shape,
           std::span<float> out) const;
  void get(const std::string& name, const std::vector<int64_t>& expected_shape,
           std::span<double> out) const;
  const std::vector<CheckpointTensor>& tensors() const { return tensors_; }

  void save(const std::filesystem::path& path) const;
  static Checkpoint load(const std::filesystem::path& path);
  // The file's bytes, and a checkpoint from them (`source` names them in error messages), e.g. to
  // send a checkpoint between the ranks of a data-parallel run.
  std::vector<std::byte> to_bytes() const;
  static Checkpoint from_bytes(const std::vector<std::byte>& data, const std::string& source);

  // Where the tensors came from ("<memory>" until loaded), used in error messages.
  const std::string& source() const { return source_; }

 private:
  void put_bytes(const std::string& name, DType dtype, const std::vector<int64_t>& shape,
                 const void* data, size_t bytes);
  template <class T>
  void get_typed(const std::string& name, const std::vector<int64_t>& expected_shape, DType dtype,
                 std::span<T> out) const;

  std::vector<CheckpointTensor> tensors_;
  std::string source_ = "<memory>";
};

std::string shape_string(const std::vector<int64_t>& shape);

}  // namespace mpyr::nn
