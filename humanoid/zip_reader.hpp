// Read-only zip archive over bytes in memory, enough for .npz files, on libzip: stored and deflate
// entries, zip64 records (and the zip64 local headers numpy writes), CRC-checked. Every defect is a
// MotionFileError naming the archive, the entry and what was expected.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mpyr::humanoid {

struct ZipEntry {
  std::string name;
  std::uint64_t index = 0;   // libzip's index of the entry in the central directory
  std::uint16_t method = 0;  // 0 stored, 8 deflate
  bool encrypted = false;
  std::uint32_t crc32 = 0;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

class ZipArchive {
 public:
  // Reads the central directory; `source` names the archive in error messages.
  ZipArchive(std::vector<unsigned char> bytes, std::string source);
  ~ZipArchive();
  ZipArchive(ZipArchive&&) noexcept;
  ZipArchive& operator=(ZipArchive&&) noexcept;

  const std::string& source() const { return source_; }
  const std::vector<ZipEntry>& entries() const { return entries_; }
  const ZipEntry* find(std::string_view name) const;  // nullptr when absent
  // Uncompressed contents; refuses entries larger than `max_bytes` before allocating. Safe to call
  // from several threads on one archive (reads are serialized).
  std::vector<unsigned char> extract(const ZipEntry& entry, std::uint64_t max_bytes) const;

 private:
  struct Handle;  // the bytes, libzip's archive over them and a mutex
  std::unique_ptr<Handle> handle_;
  std::string source_;
  std::vector<ZipEntry> entries_;
};

}  // namespace mpyr::humanoid
