// Checksummed writers and sources: the hash is updated with every byte as it goes by.
#include "humanoid/hashed_stream.hpp"

#include <algorithm>
#include <cstring>

namespace mpyr::humanoid {

std::uint64_t fnv1a64_update(std::uint64_t hash, const unsigned char* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 1099511628211ull;
  return hash;
}

void HashedWriter::write(const void* p, std::size_t n) {
  if (n == 0) return;
  put(p, n);
  hash_ = fnv1a64_update(hash_, static_cast<const unsigned char*>(p), n);
  written_ += n;
}

void BufferWriter::put(const void* p, std::size_t n) {
  const auto* bytes = static_cast<const unsigned char*>(p);
  bytes_.insert(bytes_.end(), bytes, bytes + n);
}

void FileWriter::put(const void* p, std::size_t n) {
  out_.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
}

void HashedSource::read(void* out, std::size_t n) {
  if (n == 0) return;
  fetch(out, n);
  hash_ = fnv1a64_update(hash_, static_cast<const unsigned char*>(out), n);
  at_ += n;
}

void HashedSource::drain() {
  std::vector<unsigned char> chunk(
      static_cast<std::size_t>(std::min<std::uint64_t>(left(), 1 << 20)));
  while (left() > 0)
    read(chunk.data(), static_cast<std::size_t>(std::min<std::uint64_t>(left(), chunk.size())));
}

void MemorySource::fetch(void* out, std::size_t n) { std::memcpy(out, data_ + at(), n); }

void FileSource::fetch(void* out, std::size_t n) {
  try {
    file_.read(out, n);
  } catch (...) {
    failed_ = true;
    throw;
  }
}

}  // namespace mpyr::humanoid
