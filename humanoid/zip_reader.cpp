// Zip reading: end-of-central-directory search, zip64 records, central directory, then per entry
// the local header (whose sizes may be placeholders, as numpy's force_zip64 writes them) and data.
#include "humanoid/zip_reader.hpp"

#include <zlib.h>

#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

constexpr std::uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50, kEndRecord = 0x06054b50;
constexpr std::uint32_t kZip64EndRecord = 0x06064b50, kZip64Locator = 0x07064b50;
constexpr std::size_t kMaxEntries = 100'000;

class Reader {
 public:
  Reader(const std::vector<unsigned char>& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& detail) const { throw MotionFileError(source_, 0, detail); }

  // Fails unless [offset, offset + size) lies inside the file.
  void need(std::uint64_t offset, std::uint64_t size, const std::string& what) const {
    if (size > bytes_.size() || offset > bytes_.size() - size)
      fail("expected " + what + " (" + std::to_string(size) + " bytes at byte " + std::to_string(offset) +
           "), found the file ending at byte " + std::to_string(bytes_.size()) + " (truncated or corrupt zip)");
  }
  std::uint64_t uint(std::uint64_t offset, int width) const {
    std::uint64_t value = 0;
    for (int i = width - 1; i >= 0; --i) value = (value << 8) | bytes_[static_cast<std::size_t>(offset) + i];
    return value;
  }
  std::uint16_t u16(std::uint64_t offset) const { return static_cast<std::uint16_t>(uint(offset, 2)); }
  std::uint32_t u32(std::uint64_t offset) const { return static_cast<std::uint32_t>(uint(offset, 4)); }
  std::uint64_t u64(std::uint64_t offset) const { return uint(offset, 8); }
  std::size_t size() const { return bytes_.size(); }

 private:
  const std::vector<unsigned char>& bytes_;
  const std::string& source_;
};

std::string hex(std::uint32_t value) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) out += kDigits[(value >> shift) & 0xF];
  return out;
}

}  // namespace

ZipArchive::ZipArchive(std::vector<unsigned char> bytes, std::string source)
    : bytes_(std::move(bytes)), source_(std::move(source)) {
  const Reader in(bytes_, source_);
  if (in.size() < 22) in.fail("expected a zip archive (an .npz file) of at least 22 bytes, found " + std::to_string(in.size()));
  // The end record is the last thing in the file, followed only by its comment (<= 65535 bytes).
  std::uint64_t end_record = 0;
  bool found = false;
  const std::uint64_t lowest = in.size() > 22 + 65535 ? in.size() - 22 - 65535 : 0;
  for (std::uint64_t at = in.size() - 22 + 1; at-- > lowest;) {
    if (in.u32(at) == kEndRecord && at + 22 + in.u16(at + 20) <= in.size()) {
      end_record = at;
      found = true;
      break;
    }
  }
  if (!found) in.fail("expected a zip end-of-central-directory record (is this an .npz file?), found none");
  if (in.u16(end_record + 4) != 0 || in.u16(end_record + 6) != 0)
    in.fail("expected a single-disk zip archive, found a multi-disk one");
  std::uint64_t entry_count = in.u16(end_record + 10);
  std::uint64_t directory_size = in.u32(end_record + 12);
  std::uint64_t directory_offset = in.u32(end_record + 16);
  if (entry_count == 0xFFFF || directory_size == 0xFFFFFFFF || directory_offset == 0xFFFFFFFF) {
    if (end_record < 20 || in.u32(end_record - 20) != kZip64Locator)
      in.fail("expected a zip64 end-of-central-directory locator before the end record at byte " + std::to_string(end_record));
    const std::uint64_t record = in.u64(end_record - 20 + 8);
    in.need(record, 56, "the zip64 end-of-central-directory record");
    if (in.u32(record) != kZip64EndRecord)
      in.fail("expected the zip64 end-of-central-directory signature at byte " + std::to_string(record) + ", found " + hex(in.u32(record)));
    entry_count = in.u64(record + 32);
    directory_size = in.u64(record + 40);
    directory_offset = in.u64(record + 48);
  }
  in.need(directory_offset, directory_size, "the central directory");
  if (entry_count > kMaxEntries || entry_count > directory_size / 46)
    in.fail("expected at most " + std::to_string(std::min<std::uint64_t>(kMaxEntries, directory_size / 46)) +
            " entries for a central directory of " + std::to_string(directory_size) + " bytes, found " +
            std::to_string(entry_count) + " declared");

  std::uint64_t at = directory_offset;
  const std::uint64_t directory_end = directory_offset + directory_size;
  for (std::uint64_t i = 0; i < entry_count; ++i) {
    const std::string which = "central directory entry " + std::to_string(i);
    if (at + 46 > directory_end) in.fail("expected " + which + " inside the central directory, found its end");
    if (in.u32(at) != kCentralHeader)
      in.fail("expected the signature of " + which + " at byte " + std::to_string(at) + ", found " + hex(in.u32(at)));
    ZipEntry entry;
    entry.flags = in.u16(at + 8);
    entry.method = in.u16(at + 10);
    entry.crc32 = in.u32(at + 16);
    entry.compressed_size = in.u32(at + 20);
    entry.uncompressed_size = in.u32(at + 24);
    const std::uint64_t name_length = in.u16(at + 28), extra_length = in.u16(at + 30), comment_length = in.u16(at + 32);
    entry.local_header_offset = in.u32(at + 42);
    const std::uint64_t record_end = at + 46 + name_length + extra_length + comment_length;
    if (record_end > directory_end) in.fail("expected " + which + " to fit in the central directory, found it running past");
    entry.name.assign(bytes_.begin() + static_cast<long>(at + 46), bytes_.begin() + static_cast<long>(at + 46 + name_length));
    // Zip64 extended information: 8-byte values for exactly the fields saturated above, in order.
    for (std::uint64_t extra = at + 46 + name_length; extra + 4 <= at + 46 + name_length + extra_length;) {
      const std::uint16_t id = in.u16(extra), length = in.u16(extra + 2);
      const std::uint64_t data = extra + 4, data_end = data + length;
      if (data_end > at + 46 + name_length + extra_length) in.fail("expected the extra fields of " + which + " to fit, found one running past");
      if (id == 0x0001) {
        std::uint64_t field = data;
        for (std::uint64_t* value : {&entry.uncompressed_size, &entry.compressed_size, &entry.local_header_offset}) {
          if (*value != 0xFFFFFFFF) continue;
          if (field + 8 > data_end) in.fail("expected a zip64 size or offset in " + which + ", found a short zip64 field");
          *value = in.u64(field);
          field += 8;
        }
      }
      extra = data_end;
    }
    entries_.push_back(std::move(entry));
    at = record_end;
  }
}

const ZipEntry* ZipArchive::find(std::string_view name) const {
  for (const ZipEntry& entry : entries_)
    if (entry.name == name) return &entry;
  return nullptr;
}

std::vector<unsigned char> ZipArchive::extract(const ZipEntry& entry, std::uint64_t max_bytes) const {
  const Reader in(bytes_, source_);
  const std::string which = "entry '" + entry.name + "'";
  const auto fail = [&](const std::string& detail) { in.fail(which + ": " + detail); };
  if (entry.flags & 0x1) fail("expected an unencrypted entry, found an encrypted one");
  if (entry.method != 0 && entry.method != 8)
    fail("expected compression method 0 (stored) or 8 (deflate), found " + std::to_string(entry.method));
  if (entry.uncompressed_size > max_bytes)
    fail("expected at most " + std::to_string(max_bytes) + " uncompressed bytes, found " + std::to_string(entry.uncompressed_size));
  in.need(entry.local_header_offset, 30, "the local header of " + which);
  if (in.u32(entry.local_header_offset) != kLocalHeader)
    fail("expected a local header signature at byte " + std::to_string(entry.local_header_offset) + ", found " +
         hex(in.u32(entry.local_header_offset)));
  const std::uint64_t data = entry.local_header_offset + 30 + in.u16(entry.local_header_offset + 26) +
                             in.u16(entry.local_header_offset + 28);
  in.need(data, entry.compressed_size, "the compressed data of " + which);
  // zlib counts in 32-bit units; .npz members of AMASS clips are megabytes, far below this.
  if (entry.compressed_size >= 0xFFFFFFFFu || entry.uncompressed_size >= 0xFFFFFFFFu)
    fail("expected an entry smaller than 4 GiB, found " + std::to_string(entry.uncompressed_size) + " bytes");

  std::vector<unsigned char> out;
  const unsigned char* source = bytes_.data() + data;
  if (entry.method == 0) {
    if (entry.compressed_size != entry.uncompressed_size)
      fail("expected equal stored and uncompressed sizes, found " + std::to_string(entry.compressed_size) + " and " +
           std::to_string(entry.uncompressed_size));
    out.assign(source, source + entry.compressed_size);
  } else {
    // Deflate expands at most ~1032:1, so a larger declared size is corruption; refusing it here
    // keeps a few flipped bits from making us allocate a gigabyte.
    if (entry.uncompressed_size > entry.compressed_size * 1032 + 64)
      fail("expected at most " + std::to_string(entry.compressed_size * 1032 + 64) + " bytes from " +
           std::to_string(entry.compressed_size) + " deflated bytes, found " + std::to_string(entry.uncompressed_size) +
           " declared (corrupt sizes)");
    // One spare byte tells "exactly the declared size" from "more than declared".
    out.resize(static_cast<std::size_t>(entry.uncompressed_size) + 1);
    z_stream stream{};
    if (inflateInit2(&stream, -MAX_WBITS) != Z_OK) fail("zlib could not start inflating");
    stream.next_in = const_cast<Bytef*>(source);
    stream.avail_in = static_cast<uInt>(entry.compressed_size);
    stream.next_out = out.data();
    stream.avail_out = static_cast<uInt>(out.size());
    const int status = inflate(&stream, Z_FINISH);
    const std::uint64_t produced = stream.total_out;
    inflateEnd(&stream);
    if (status != Z_STREAM_END) {
      if (stream.avail_out == 0) fail("expected " + std::to_string(entry.uncompressed_size) + " bytes after inflating, found more");
      fail("expected a valid deflate stream, found corrupt or truncated data (zlib status " + std::to_string(status) + ")");
    }
    if (produced != entry.uncompressed_size)
      fail("expected " + std::to_string(entry.uncompressed_size) + " bytes after inflating, found " + std::to_string(produced));
    out.resize(static_cast<std::size_t>(produced));
  }
  const auto crc = static_cast<std::uint32_t>(::crc32(0L, out.data(), static_cast<uInt>(out.size())));
  if (crc != entry.crc32) fail("expected CRC-32 " + hex(entry.crc32) + ", found " + hex(crc) + " (corrupt data)");
  return out;
}

}  // namespace mpyr::humanoid
