// Byte streams that keep the FNV-1a 64 checksum of what passes through them, so that the
// motion-set file (motion_set_file.cpp) is written and read in one pass: writers into a buffer
// or a file, sources of a known number of bytes from memory or a file.
#pragma once

#include <cstdint>
#include <fstream>
#include <vector>

#include "humanoid/file_io.hpp"

namespace mpyr::humanoid {

constexpr std::uint64_t kFnv1a64Basis = 14695981039346656037ull;
// FNV-1a 64 of `hash`'s bytes followed by data[0, size); fnv1a64 starts from kFnv1a64Basis.
std::uint64_t fnv1a64_update(std::uint64_t hash, const unsigned char* data, std::size_t size);

class HashedWriter {
 public:
  virtual ~HashedWriter() = default;
  void write(const void* p, std::size_t n);
  std::uint64_t written() const { return written_; }
  std::uint64_t hash() const { return hash_; }

 protected:
  virtual void put(const void* p, std::size_t n) = 0;

 private:
  std::uint64_t written_ = 0, hash_ = kFnv1a64Basis;
};

// Appends to a vector.
class BufferWriter final : public HashedWriter {
 public:
  explicit BufferWriter(std::vector<unsigned char>& bytes) : bytes_(bytes) {}

 private:
  void put(const void* p, std::size_t n) override;
  std::vector<unsigned char>& bytes_;
};

// Writes to a stream; its state says whether the writes failed.
class FileWriter final : public HashedWriter {
 public:
  explicit FileWriter(std::ofstream& out) : out_(out) {}

 private:
  void put(const void* p, std::size_t n) override;
  std::ofstream& out_;
};

// `size` bytes, read in order.
class HashedSource {
 public:
  explicit HashedSource(std::uint64_t size) : size_(size) {}
  virtual ~HashedSource() = default;
  // The next n bytes (the caller checks left() first).
  void read(void* out, std::size_t n);
  // Reads what is left, so that hash() covers all the bytes.
  void drain();
  std::uint64_t at() const { return at_; }
  std::uint64_t left() const { return size_ - at_; }
  std::uint64_t hash() const { return hash_; }
  // True once the file under the source failed to deliver bytes.
  virtual bool failed() const { return false; }

 protected:
  virtual void fetch(void* out, std::size_t n) = 0;

 private:
  std::uint64_t size_, at_ = 0, hash_ = kFnv1a64Basis;
};

class MemorySource final : public HashedSource {
 public:
  MemorySource(const unsigned char* data, std::uint64_t size) : HashedSource(size), data_(data) {}

 private:
  void fetch(void* out, std::size_t n) override;
  const unsigned char* data_;
};

// The next `size` bytes of an open file; InputFile's MotionFileError when they are not there.
class FileSource final : public HashedSource {
 public:
  FileSource(InputFile& file, std::uint64_t size) : HashedSource(size), file_(file) {}
  bool failed() const override { return failed_; }

 private:
  void fetch(void* out, std::size_t n) override;
  InputFile& file_;
  bool failed_ = false;
};

}  // namespace mpyr::humanoid
