// Zip reading on libzip over an in-memory buffer source. libzip finds the end record, follows the
// zip64 records and the central directory, parses the local headers, inflates and checks CRC-32s;
// this file turns its error codes into MotionFileErrors that say what was expected, and adds the
// checks an untrusted .npz needs before allocating (entry count, entry size, deflate ratio).
#include "humanoid/zip_reader.hpp"

#include <zip.h>

#include <mutex>

#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

constexpr std::uint64_t kMaxEntries = 100'000;

std::string hex(std::uint32_t value) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) out += kDigits[(value >> shift) & 0xF];
  return out;
}

// What a libzip error code means for an archive read from memory, phrased as expected/found.
std::string describe(int code, const std::string& libzip_text) {
  std::string what;
  switch (code) {
    case ZIP_ER_NOZIP:
      what = "expected a zip end-of-central-directory record (is this an .npz file?), found none";
      break;
    case ZIP_ER_MULTIDISK:
      what = "expected a single-disk zip archive, found a multi-disk one";
      break;
    case ZIP_ER_INCONS:
    case ZIP_ER_EOF:
    case ZIP_ER_SEEK:
    case ZIP_ER_READ:
      what = "expected a consistent zip archive, found headers or sizes pointing outside the file (truncated or corrupt zip)";
      break;
    case ZIP_ER_CRC:
      what = "expected data matching its CRC-32, found a mismatch (corrupt data)";
      break;
    case ZIP_ER_COMPRESSED_DATA:
    case ZIP_ER_ZLIB:
      what = "expected a valid deflate stream, found corrupt or truncated data";
      break;
    case ZIP_ER_COMPNOTSUPP:
      what = "expected compression method 0 (stored) or 8 (deflate), found another";
      break;
    case ZIP_ER_ENCRNOTSUPP:
    case ZIP_ER_NOPASSWD:
      what = "expected an unencrypted entry, found an encrypted one";
      break;
    case ZIP_ER_MEMORY:
      what = "expected to allocate the zip structures, found memory exhausted";
      break;
    default:
      what = "expected a readable zip archive, found an error";
      break;
  }
  what += " (libzip: ";
  what += libzip_text;
  what += ")";
  return what;
}

std::string describe(zip_error_t* error) { return describe(zip_error_code_zip(error), zip_error_strerror(error)); }

}  // namespace

struct ZipArchive::Handle {
  std::vector<unsigned char> bytes;
  zip_t* archive = nullptr;
  std::mutex mutex;  // a zip_t is not safe for concurrent reads
  ~Handle() {
    if (archive != nullptr) zip_discard(archive);
  }
};

ZipArchive::ZipArchive(std::vector<unsigned char> bytes, std::string source)
    : handle_(std::make_unique<Handle>()), source_(std::move(source)) {
  const auto fail = [&](const std::string& detail) { throw MotionFileError(source_, 0, detail); };
  handle_->bytes = std::move(bytes);
  const std::vector<unsigned char>& data = handle_->bytes;
  if (data.size() < 22) fail("expected a zip archive (an .npz file) of at least 22 bytes, found " + std::to_string(data.size()));

  zip_error_t error;
  zip_error_init(&error);
  // freep 0: the source reads our buffer in place and never frees it.
  zip_source_t* buffer = zip_source_buffer_create(data.data(), data.size(), 0, &error);
  if (buffer == nullptr) {
    const std::string detail = describe(&error);
    zip_error_fini(&error);
    fail(detail);
  }
  handle_->archive = zip_open_from_source(buffer, ZIP_RDONLY, &error);
  if (handle_->archive == nullptr) {
    zip_source_free(buffer);  // still ours when opening failed
    const std::string detail = describe(&error);
    zip_error_fini(&error);
    fail(detail);
  }
  zip_error_fini(&error);

  const zip_int64_t count = zip_get_num_entries(handle_->archive, 0);
  if (count < 0 || static_cast<std::uint64_t>(count) > kMaxEntries)
    fail("expected at most " + std::to_string(kMaxEntries) + " entries, found " + std::to_string(count) + " declared");
  entries_.reserve(static_cast<std::size_t>(count));
  for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat_index(handle_->archive, i, 0, &stat) != 0)
      fail("central directory entry " + std::to_string(i) + ": " + describe(zip_get_error(handle_->archive)));
    constexpr zip_uint64_t kNeeded = ZIP_STAT_NAME | ZIP_STAT_SIZE | ZIP_STAT_COMP_SIZE | ZIP_STAT_COMP_METHOD | ZIP_STAT_CRC;
    if ((stat.valid & kNeeded) != kNeeded)
      fail("expected a name, sizes, method and CRC-32 in central directory entry " + std::to_string(i) + ", found some missing");
    ZipEntry entry;
    entry.name = stat.name;
    entry.index = i;
    entry.method = static_cast<std::uint16_t>(stat.comp_method);
    entry.encrypted = (stat.valid & ZIP_STAT_ENCRYPTION_METHOD) != 0 && stat.encryption_method != ZIP_EM_NONE;
    entry.crc32 = stat.crc;
    entry.compressed_size = stat.comp_size;
    entry.uncompressed_size = stat.size;
    entries_.push_back(std::move(entry));
  }
}

ZipArchive::~ZipArchive() = default;
ZipArchive::ZipArchive(ZipArchive&&) noexcept = default;
ZipArchive& ZipArchive::operator=(ZipArchive&&) noexcept = default;

const ZipEntry* ZipArchive::find(std::string_view name) const {
  for (const ZipEntry& entry : entries_)
    if (entry.name == name) return &entry;
  return nullptr;
}

std::vector<unsigned char> ZipArchive::extract(const ZipEntry& entry, std::uint64_t max_bytes) const {
  const std::string which = "entry '" + entry.name + "'";
  const auto fail = [&](const std::string& detail) { throw MotionFileError(source_, 0, which + ": " + detail); };
  // Checked here, before libzip is asked: a bzip2/xz member (which this libzip could inflate) is
  // not what numpy writes, and an encrypted one needs a password we never have.
  if (entry.encrypted) fail("expected an unencrypted entry, found an encrypted one");
  if (entry.method != 0 && entry.method != 8)
    fail("expected compression method 0 (stored) or 8 (deflate), found " + std::to_string(entry.method));
  if (entry.uncompressed_size > max_bytes)
    fail("expected at most " + std::to_string(max_bytes) + " uncompressed bytes, found " + std::to_string(entry.uncompressed_size));
  if (entry.method == 0 && entry.compressed_size != entry.uncompressed_size)
    fail("expected equal stored and uncompressed sizes, found " + std::to_string(entry.compressed_size) + " and " +
         std::to_string(entry.uncompressed_size));
  // Deflate expands at most ~1032:1, so a larger declared size is corruption; refusing it here
  // keeps a few flipped bits from making us allocate a gigabyte.
  if (entry.method == 8 && entry.uncompressed_size > entry.compressed_size * 1032 + 64)
    fail("expected at most " + std::to_string(entry.compressed_size * 1032 + 64) + " bytes from " +
         std::to_string(entry.compressed_size) + " deflated bytes, found " + std::to_string(entry.uncompressed_size) +
         " declared (corrupt sizes)");
  if (entry.compressed_size > handle_->bytes.size())
    fail("expected " + std::to_string(entry.compressed_size) + " compressed bytes inside the file, found the file ending at byte " +
         std::to_string(handle_->bytes.size()) + " (truncated or corrupt zip)");

  const std::lock_guard<std::mutex> lock(handle_->mutex);
  zip_file_t* file = zip_fopen_index(handle_->archive, entry.index, 0);
  if (file == nullptr) fail(describe(zip_get_error(handle_->archive)));
  // One spare byte tells "exactly the declared size" from "more than declared".
  std::vector<unsigned char> out(static_cast<std::size_t>(entry.uncompressed_size) + 1);
  std::uint64_t produced = 0;
  int code = ZIP_ER_OK;
  std::string problem;
  while (produced < out.size()) {
    const zip_int64_t got = zip_fread(file, out.data() + produced, out.size() - produced);
    if (got < 0) {
      code = zip_error_code_zip(zip_file_get_error(file));
      problem = describe(zip_file_get_error(file));
      break;
    }
    if (got == 0) break;
    produced += static_cast<std::uint64_t>(got);
  }
  zip_fclose(file);
  // libzip checks the CRC-32 when the data ends; say which value the directory promised.
  if (code == ZIP_ER_CRC) fail("expected CRC-32 " + hex(entry.crc32) + ", found data that does not match it (corrupt data)");
  if (!problem.empty()) fail(problem);
  if (produced > entry.uncompressed_size) fail("expected " + std::to_string(entry.uncompressed_size) + " bytes after inflating, found more");
  if (produced != entry.uncompressed_size)
    fail("expected " + std::to_string(entry.uncompressed_size) + " bytes after inflating, found " + std::to_string(produced));
  out.resize(static_cast<std::size_t>(produced));
  return out;
}

}  // namespace mpyr::humanoid
