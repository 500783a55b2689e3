// Owning row-major 2-D tensors over 64-byte aligned storage, the one container nn/ passes around.
// Vectors are 1 x n tensors; every batch of rows is contiguous so GEMM can use it directly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <span>
#include <vector>

namespace mpyr::nn {

// 64-byte alignment puts every row start that is a multiple of 16 floats on an AVX-512 line.
template <class T>
struct AlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t alignment{64};
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t count) {
    return static_cast<T*>(::operator new(count * sizeof(T), alignment));
  }
  void deallocate(T* pointer, std::size_t) { ::operator delete(pointer, alignment); }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const {
    return true;
  }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

template <class T>
class Tensor {
 public:
  Tensor() = default;
  Tensor(int64_t rows, int64_t cols, T fill = T(0))
      : rows_(rows), cols_(cols), values_(static_cast<size_t>(rows * cols), fill) {}

  int64_t rows() const { return rows_; }
  int64_t cols() const { return cols_; }
  int64_t size() const { return rows_ * cols_; }
  T* data() { return values_.data(); }
  const T* data() const { return values_.data(); }
  T* row(int64_t r) { return values_.data() + r * cols_; }
  const T* row(int64_t r) const { return values_.data() + r * cols_; }
  T& operator()(int64_t r, int64_t c) { return values_[static_cast<size_t>(r * cols_ + c)]; }
  const T& operator()(int64_t r, int64_t c) const {
    return values_[static_cast<size_t>(r * cols_ + c)];
  }
  std::span<T> span() { return {values_.data(), static_cast<size_t>(size())}; }
  std::span<const T> span() const { return {values_.data(), static_cast<size_t>(size())}; }

  // Keeps capacity when shrinking, so a workspace sized once for the largest batch never
  // reallocates for smaller ones.
  void resize(int64_t rows, int64_t cols) {
    rows_ = rows;
    cols_ = cols;
    if (static_cast<size_t>(rows * cols) > values_.size())
      values_.resize(static_cast<size_t>(rows * cols));
  }
  void fill(T value) {
    for (int64_t i = 0; i < size(); ++i) values_[static_cast<size_t>(i)] = value;
  }

 private:
  int64_t rows_ = 0;
  int64_t cols_ = 0;
  AlignedVector<T> values_;
};

}  // namespace mpyr::nn
