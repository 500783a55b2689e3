// Read-only zip archive over bytes in memory, enough for .npz files: stored and deflate entries
// (through zlib), zip64 sizes, CRC-checked. Every defect is a MotionFileError naming the archive,
// the entry and the byte offset.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mpyr::humanoid {

struct ZipEntry {
  std::string name;
  std::uint16_t method = 0;  // 0 stored, 8 deflate
  std::uint16_t flags = 0;
  std::uint32_t crc32 = 0;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint64_t local_header_offset = 0;
};

class ZipArchive {
 public:
  // Reads the central directory; `source` names the archive in error messages.
  ZipArchive(std::vector<unsigned char> bytes, std::string source);

  const std::string& source() const { return source_; }
  const std::vector<ZipEntry>& entries() const { return entries_; }
  const ZipEntry* find(std::string_view name) const;  // nullptr when absent
  // Uncompressed contents; refuses entries larger than `max_bytes` before allocating.
  std::vector<unsigned char> extract(const ZipEntry& entry, std::uint64_t max_bytes) const;

 private:
  std::vector<unsigned char> bytes_;
  std::string source_;
  std::vector<ZipEntry> entries_;
};

}  // namespace mpyr::humanoid
