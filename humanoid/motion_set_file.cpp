// Motion-set encoding: little-endian header (magic, version, clip count, payload size, FNV-1a 64
// of the payload) then per clip its name, source, rate, weight, frame count and three arrays of
// doubles. Every count is checked against the bytes left before anything is allocated.
#include "humanoid/motion_set_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "humanoid/file_io.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

constexpr char kMagic[8] = {'M', 'P', 'Y', 'R', 'M', 'S', 'E', 'T'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;
constexpr std::uint32_t kMaxClips = 1u << 20;
constexpr std::uint32_t kMaxString = 4096;

class Writer {
 public:
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u64(std::uint64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  void doubles(const std::vector<double>& v) {
    for (double x : v) f64(x);
  }
  void raw(const void* p, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = bytes.size();
    bytes.resize(at + n);
    std::memcpy(bytes.data() + at, p, n);
  }
  std::vector<unsigned char> bytes;
};
static_assert(std::endian::native == std::endian::little, "motion-set files are little-endian");

class Reader {
 public:
  Reader(const unsigned char* data, std::size_t size, const std::string& source) : data_(data), size_(size), source_(source) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw MotionFileError(source_, 0, "byte " + std::to_string(at_) + ": " + what);
  }
  void need(std::size_t n, const char* what) const {
    if (size_ - at_ < n)
      fail(std::string("expected ") + what + " (" + std::to_string(n) + " bytes), found " + std::to_string(size_ - at_) +
           " bytes left (truncated file)");
  }
  std::uint32_t u32(const char* what) {
    std::uint32_t v;
    get(&v, 4, what);
    return v;
  }
  double f64(const char* what) {
    double v;
    get(&v, 8, what);
    return v;
  }
  std::string str(const char* what) {
    const std::uint32_t n = u32(what);
    if (n > kMaxString) fail(std::string("expected ") + what + " of at most 4096 bytes, found length " + std::to_string(n));
    need(n, what);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return s;
  }
  std::vector<double> doubles(std::size_t count, const char* what) {
    if (count > (size_ - at_) / 8) need(count * 8, what);
    std::vector<double> v(count);
    std::memcpy(v.data(), data_ + at_, count * 8);
    at_ += count * 8;
    for (double x : v)
      if (!std::isfinite(x)) fail(std::string("expected finite ") + what + ", found a non-finite value");
    return v;
  }
  bool done() const { return at_ == size_; }
  std::size_t left() const { return size_ - at_; }

 private:
  void get(void* out, std::size_t n, const char* what) {
    need(n, what);
    std::memcpy(out, data_ + at_, n);
    at_ += n;
  }
  const unsigned char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  const std::string& source_;
};

}  // namespace

std::uint64_t fnv1a64(const unsigned char* data, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 1099511628211ull;
  return h;
}

std::vector<unsigned char> encode_motion_set(const MotionSet& set) {
  Writer payload;
  for (const MotionClip& c : set.clips) {
    const auto n = static_cast<std::size_t>(c.frame_count);
    if (c.root_position.size() != 3 * n || c.root_rotation.size() != 4 * n || c.hinge_angle.size() != kHingeCount * n)
      throw std::invalid_argument("encode_motion_set: clip '" + c.name + "' has arrays that do not match its frame count");
    payload.str(c.name);
    payload.str(c.source);
    payload.f64(c.fps);
    payload.f64(c.weight);
    payload.u32(static_cast<std::uint32_t>(c.frame_count));
    payload.doubles(c.root_position);
    payload.doubles(c.root_rotation);
    payload.doubles(c.hinge_angle);
  }
  Writer file;
  file.raw(kMagic, 8);
  file.u32(kMotionSetVersion);
  file.u32(static_cast<std::uint32_t>(set.clips.size()));
  file.u64(payload.bytes.size());
  file.u64(fnv1a64(payload.bytes.data(), payload.bytes.size()));
  file.raw(payload.bytes.data(), payload.bytes.size());
  return file.bytes;
}

MotionSet decode_motion_set(const std::vector<unsigned char>& bytes, const std::string& source) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw MotionFileError(source, 0, "expected a motion-set file (magic 'MPYRMSET'), found " +
                                         quote_input({reinterpret_cast<const char*>(bytes.data()), std::min<std::size_t>(bytes.size(), 8)}));
  if (bytes.size() < kHeaderBytes)
    throw MotionFileError(source, 0, "expected a " + std::to_string(kHeaderBytes) + "-byte header, found " +
                                         std::to_string(bytes.size()) + " bytes (truncated file)");
  std::uint32_t version, clips;
  std::uint64_t payload_size, checksum;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&clips, bytes.data() + 12, 4);
  std::memcpy(&payload_size, bytes.data() + 16, 8);
  std::memcpy(&checksum, bytes.data() + 24, 8);
  if (version != kMotionSetVersion)
    throw MotionFileError(source, 0, "expected motion-set version " + std::to_string(kMotionSetVersion) + ", found " +
                                         std::to_string(version));
  const std::size_t actual = bytes.size() - kHeaderBytes;
  if (payload_size != actual)
    throw MotionFileError(source, 0, "expected " + std::to_string(payload_size) + " payload bytes after the header, found " +
                                         std::to_string(actual) + (actual < payload_size ? " (truncated file)" : " (trailing bytes)"));
  const std::uint64_t computed = fnv1a64(bytes.data() + kHeaderBytes, actual);
  if (computed != checksum) {
    char detail[128];
    std::snprintf(detail, sizeof detail, "expected payload checksum %016llx, found %016llx (corrupt file)",
                  static_cast<unsigned long long>(checksum), static_cast<unsigned long long>(computed));
    throw MotionFileError(source, 0, detail);
  }
  if (clips > kMaxClips) throw MotionFileError(source, 0, "expected at most 2^20 clips, found " + std::to_string(clips));
  Reader r(bytes.data() + kHeaderBytes, actual, source);
  MotionSet set;
  for (std::uint32_t i = 0; i < clips; ++i) {
    MotionClip c;
    c.name = r.str("clip name");
    c.source = r.str("clip source");
    c.fps = r.f64("frame rate");
    c.weight = r.f64("weight");
    if (!(c.fps > 0 && c.fps <= 10000)) r.fail("clip '" + c.name + "': expected a frame rate in (0, 10000], found " + std::to_string(c.fps));
    if (!(c.weight > 0 && std::isfinite(c.weight))) r.fail("clip '" + c.name + "': expected a positive weight, found " + std::to_string(c.weight));
    const std::uint32_t frames = r.u32("frame count");
    if (frames == 0 || frames > r.left() / (8 * (3 + 4 + kHingeCount)) + 1)
      r.need(static_cast<std::size_t>(frames ? frames : 1) * 8 * (3 + 4 + kHingeCount), "clip frames");
    c.frame_count = static_cast<int>(frames);
    c.root_position = r.doubles(3ull * frames, "root positions");
    c.root_rotation = r.doubles(4ull * frames, "root rotations");
    c.hinge_angle = r.doubles(static_cast<std::size_t>(kHingeCount) * frames, "hinge angles");
    for (std::uint32_t f = 0; f < frames; ++f) {
      const double* q = &c.root_rotation[4ull * f];
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (std::abs(norm - 1.0) > 1e-6)
        r.fail("clip '" + c.name + "' frame " + std::to_string(f) + ": expected a unit root quaternion, found norm " + std::to_string(norm));
    }
    set.clips.push_back(std::move(c));
  }
  if (!r.done()) r.fail("expected the end of the payload after " + std::to_string(clips) + " clips, found more bytes");
  return set;
}

void save_motion_set(const std::string& path, const MotionSet& set) {
  const std::vector<unsigned char> bytes = encode_motion_set(set);
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw MotionFileError(path, 0, "expected a writable file, could not create '" + temporary + "'");
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw MotionFileError(path, 0, "expected to write " + std::to_string(bytes.size()) + " bytes, the write failed");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::remove(temporary.c_str());
    throw MotionFileError(path, 0, "expected to replace the file, rename failed: " + error.message());
  }
}

MotionSet load_motion_set(const std::string& path) {
  return decode_motion_set(read_file_bytes(path, std::uint64_t{1} << 32), path);
}

}  // namespace mpyr::humanoid
