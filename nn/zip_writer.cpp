// ZipWriter: local headers with alignment padding, then the central directory and its end record
// (PKWARE APPNOTE 4.3.7, 4.3.12, 4.3.16), all little-endian.
#include "nn/zip_writer.hpp"

#include <zlib.h>

#include <limits>
#include <stdexcept>

#include "nn/binary_file.hpp"

namespace mpyr::nn {
namespace {

constexpr uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50, kEndRecord = 0x06054b50;
constexpr uint16_t kVersion = 20;    // 2.0: the oldest that every reader accepts
constexpr uint16_t kDosDate = 0x21;  // 1980-01-01
constexpr uint16_t kPaddingId =
    0x6d70;  // our extra-field id for alignment padding; readers skip it
constexpr size_t kLocalHeaderSize = 30;

void put16(std::string& out, uint16_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>(v >> 8));
}
void put32(std::string& out, uint32_t v) {
  put16(out, static_cast<uint16_t>(v & 0xffff));
  put16(out, static_cast<uint16_t>(v >> 16));
}

// The fields local and central headers share, from "version needed" to the name length.
void put_common(std::string& out, uint32_t crc, uint32_t size, size_t name_size) {
  put16(out, kVersion);  // version needed to extract
  put16(out, 0);         // flags
  put16(out, 0);         // method: stored
  put16(out, 0);         // time
  put16(out, kDosDate);
  put32(out, crc);
  put32(out, size);  // compressed
  put32(out, size);  // uncompressed
  put16(out, static_cast<uint16_t>(name_size));
}

uint32_t checked_u32(size_t value, const std::string& what) {
  if (value > std::numeric_limits<uint32_t>::max())
    throw std::length_error("ZipWriter: " + what + " passes 4 GiB (no zip64 support)");
  return static_cast<uint32_t>(value);
}

}  // namespace

ZipWriter::ZipWriter(uint32_t alignment) : alignment_(alignment) {
  if (alignment == 0 || alignment > 4096)  // the padding must fit a 16-bit extra-field length
    throw std::invalid_argument("ZipWriter: alignment " + std::to_string(alignment) +
                                ", expected 1 to 4096");
}

void ZipWriter::add(const std::string& name, std::string_view data) {
  if (name.empty() || name.size() > std::numeric_limits<uint16_t>::max())
    throw std::invalid_argument("ZipWriter: entry name of " + std::to_string(name.size()) +
                                " bytes");
  for (const Entry& entry : entries_)
    if (entry.name == name) throw std::invalid_argument("ZipWriter: entry " + name + " twice");
  if (entries_.size() == std::numeric_limits<uint16_t>::max())
    throw std::length_error("ZipWriter: more than 65535 entries (no zip64 support)");
  Entry entry;
  entry.name = name;
  entry.offset = checked_u32(body_.size(), "the offset of entry " + name);
  entry.size = checked_u32(data.size(), "entry " + name);
  entry.crc32 = static_cast<uint32_t>(
      ::crc32_z(0L, reinterpret_cast<const Bytef*>(data.data()), data.size()));
  // The padding field needs its own 4-byte header, so it is 4 + pad bytes long.
  const size_t unpadded = body_.size() + kLocalHeaderSize + name.size() + 4;
  const size_t pad = (alignment_ - unpadded % alignment_) % alignment_;
  entry.extra = alignment_ > 1 ? static_cast<uint16_t>(4 + pad) : 0;
  checked_u32(unpadded - 4 + entry.extra + data.size(), "the archive");  // before any byte is added

  put32(body_, kLocalHeader);
  put_common(body_, entry.crc32, entry.size, name.size());
  put16(body_, entry.extra);
  body_ += name;
  if (entry.extra > 0) {
    put16(body_, kPaddingId);
    put16(body_, static_cast<uint16_t>(pad));
    body_.append(pad, '\0');
  }
  body_.append(data);
  entries_.push_back(std::move(entry));
}

std::string ZipWriter::finish() const {
  std::string out = body_;
  const uint32_t directory_offset = checked_u32(out.size(), "the archive");
  for (const Entry& entry : entries_) {
    put32(out, kCentralHeader);
    put16(out, kVersion);  // version made by (MS-DOS attributes)
    put_common(out, entry.crc32, entry.size, entry.name.size());
    put16(out, 0);  // extra length: the padding lives in the local header only
    put16(out, 0);  // comment length
    put16(out, 0);  // disk number
    put16(out, 0);  // internal attributes
    put32(out, 0);  // external attributes
    put32(out, entry.offset);
    out += entry.name;
  }
  const uint32_t directory_size = checked_u32(out.size() - directory_offset, "the directory");
  put32(out, kEndRecord);
  put16(out, 0);  // this disk
  put16(out, 0);  // disk of the directory
  put16(out, static_cast<uint16_t>(entries_.size()));
  put16(out, static_cast<uint16_t>(entries_.size()));
  put32(out, directory_size);
  put32(out, directory_offset);
  put16(out, 0);  // comment length
  checked_u32(out.size(), "the archive");
  return out;
}

void ZipWriter::save(const std::filesystem::path& path) const { write_binary_file(path, finish()); }

}  // namespace mpyr::nn
