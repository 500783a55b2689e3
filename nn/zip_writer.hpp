// Zip archives written in memory, stored (uncompressed) entries only: the container of .npz arrays
// and of PyTorch's state-dict files. Each entry's data starts at a multiple of `alignment` bytes
// from the archive start (padding in the local header's extra field, as PyTorch's own writer
// does, so readers may map tensors in place). No zip64: an archive past 4 GiB or 65,535 entries
// is refused with std::length_error. Timestamps are fixed (1980-01-01), so equal inputs give
// equal bytes.
//
// Hand-written on purpose, while reading is libzip (humanoid/zip_reader.hpp): libzip 1.7 cannot
// align entry data (it places each record when the archive is closed; a small state dict written
// with it had its records' data at bytes 46, 390, 450, 502 and 551), and the alignment is what
// PyTorch's reader needs. docs/export.md has the measurement.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mpyr::nn {

class ZipWriter {
 public:
  // alignment: 1 (none) to 4096 bytes.
  explicit ZipWriter(uint32_t alignment = 64);

  // Appends an entry; names must be unique (std::invalid_argument otherwise).
  void add(const std::string& name, std::string_view data);
  // The whole archive: the entries so far, the central directory and the end record.
  std::string finish() const;
  // finish() written through write_binary_file.
  void save(const std::filesystem::path& path) const;

 private:
  struct Entry {
    std::string name;
    uint32_t crc32 = 0;
    uint32_t size = 0;
    uint32_t offset = 0;  // of the local header
    uint16_t extra = 0;   // bytes of padding extra field in the local header
  };
  uint32_t alignment_;
  std::string body_;  // local headers and data
  std::vector<Entry> entries_;
};

}  // namespace mpyr::nn
