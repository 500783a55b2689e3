// Motion-set encoding: little-endian header (magic, version, clip count, payload size, FNV-1a 64
// of the payload) then per clip its name, source, rate, weight, frame count and three arrays of
// doubles. Every count is checked against the bytes left before anything is allocated. Files are
// written and read in one pass, without the whole file in memory beside the set: the checksum is
// summed as the payload goes by, written into the header last (save) or compared at the end
// (load), where a mismatch takes precedence over any decoding error, as if checked first.
#include "humanoid/motion_set_file.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "humanoid/file_io.hpp"
#include "humanoid/hashed_stream.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

constexpr char kMagic[8] = {'M', 'P', 'Y', 'R', 'M', 'S', 'E', 'T'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;
constexpr std::uint32_t kMaxClips = 1u << 20;
constexpr std::uint32_t kMaxString = 4096;
static_assert(std::endian::native == std::endian::little, "motion-set files are little-endian");

// The payload's fields, into a buffer or a file.
class Writer {
 public:
  explicit Writer(HashedWriter& out) : out_(out) {}
  void u32(std::uint32_t v) { out_.write(&v, 4); }
  void f64(double v) { out_.write(&v, 8); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.write(s.data(), s.size());
  }
  void doubles(const std::vector<double>& v) { out_.write(v.data(), v.size() * 8); }

 private:
  HashedWriter& out_;
};

void check_clips(const MotionSet& set) {
  for (const MotionClip& c : set.clips) {
    const auto n = static_cast<std::size_t>(c.frame_count);
    if (c.root_position.size() != 3 * n || c.root_rotation.size() != 4 * n || c.hinge_angle.size() != kHingeCount * n)
      throw std::invalid_argument("encode_motion_set: clip '" + c.name + "' has arrays that do not match its frame count");
  }
}

std::uint64_t payload_bytes(const MotionSet& set) {
  std::uint64_t bytes = 0;
  for (const MotionClip& c : set.clips)
    bytes += 4 + c.name.size() + 4 + c.source.size() + 8 + 8 + 4 +
             8 * (c.root_position.size() + c.root_rotation.size() + c.hinge_angle.size());
  return bytes;
}

void encode_clip(HashedWriter& out, const MotionClip& c) {
  Writer payload(out);
  payload.str(c.name);
  payload.str(c.source);
  payload.f64(c.fps);
  payload.f64(c.weight);
  payload.u32(static_cast<std::uint32_t>(c.frame_count));
  payload.doubles(c.root_position);
  payload.doubles(c.root_rotation);
  payload.doubles(c.hinge_angle);
}

std::array<unsigned char, kHeaderBytes> encode_header(std::size_t clips, const HashedWriter& payload) {
  std::array<unsigned char, kHeaderBytes> header;
  const std::uint32_t version = kMotionSetVersion, count = static_cast<std::uint32_t>(clips);
  const std::uint64_t size = payload.written(), checksum = payload.hash();
  std::memcpy(header.data(), kMagic, 8);
  std::memcpy(header.data() + 8, &version, 4);
  std::memcpy(header.data() + 12, &count, 4);
  std::memcpy(header.data() + 16, &size, 8);
  std::memcpy(header.data() + 24, &checksum, 8);
  return header;
}

class Reader {
 public:
  Reader(HashedSource& in, const std::string& source) : in_(in), source_(source) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw MotionFileError(source_, 0, "byte " + std::to_string(in_.at()) + ": " + what);
  }
  void need(std::size_t n, const char* what) const {
    if (left() < n)
      fail(std::string("expected ") + what + " (" + std::to_string(n) + " bytes), found " + std::to_string(left()) +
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
    std::string s(n, '\0');
    in_.read(s.data(), n);
    return s;
  }
  std::vector<double> doubles(std::size_t count, const char* what) {
    if (count > left() / 8) need(count * 8, what);
    std::vector<double> v(count);
    in_.read(v.data(), count * 8);
    for (double x : v)
      if (!std::isfinite(x)) fail(std::string("expected finite ") + what + ", found a non-finite value");
    return v;
  }
  bool done() const { return left() == 0; }
  std::size_t left() const { return static_cast<std::size_t>(in_.left()); }

 private:
  void get(void* out, std::size_t n, const char* what) {
    need(n, what);
    in_.read(out, n);
  }
  HashedSource& in_;
  const std::string& source_;
};

struct Header {
  std::uint32_t clips = 0;
  std::uint64_t payload_size = 0, checksum = 0;
};

// The header of a file of `size` bytes whose first min(size, 32) bytes are at `head`.
Header decode_header(const unsigned char* head, std::uint64_t size, const std::string& source) {
  if (size < 8 || std::memcmp(head, kMagic, 8) != 0)
    throw MotionFileError(source, 0, "expected a motion-set file (magic 'MPYRMSET'), found " +
                                         quote_input({reinterpret_cast<const char*>(head), static_cast<std::size_t>(std::min<std::uint64_t>(size, 8))}));
  if (size < kHeaderBytes)
    throw MotionFileError(source, 0, "expected a " + std::to_string(kHeaderBytes) + "-byte header, found " +
                                         std::to_string(size) + " bytes (truncated file)");
  std::uint32_t version;
  Header header;
  std::memcpy(&version, head + 8, 4);
  std::memcpy(&header.clips, head + 12, 4);
  std::memcpy(&header.payload_size, head + 16, 8);
  std::memcpy(&header.checksum, head + 24, 8);
  if (version != kMotionSetVersion)
    throw MotionFileError(source, 0, "expected motion-set version " + std::to_string(kMotionSetVersion) + ", found " +
                                         std::to_string(version));
  const std::uint64_t actual = size - kHeaderBytes;
  if (header.payload_size != actual)
    throw MotionFileError(source, 0, "expected " + std::to_string(header.payload_size) + " payload bytes after the header, found " +
                                         std::to_string(actual) + (actual < header.payload_size ? " (truncated file)" : " (trailing bytes)"));
  return header;
}

// Throws when the payload read so far (all of it) does not have the header's checksum.
void check_checksum(const HashedSource& in, const Header& header, const std::string& source) {
  if (in.hash() == header.checksum) return;
  char detail[128];
  std::snprintf(detail, sizeof detail, "expected payload checksum %016llx, found %016llx (corrupt file)",
                static_cast<unsigned long long>(header.checksum), static_cast<unsigned long long>(in.hash()));
  throw MotionFileError(source, 0, detail);
}

MotionSet decode_clips(HashedSource& in, const Header& header, const std::string& source) {
  const std::uint32_t clips = header.clips;
  Reader r(in, source);
  MotionSet set;
  if (clips > kMaxClips) throw MotionFileError(source, 0, "expected at most 2^20 clips, found " + std::to_string(clips));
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

// The clips of the payload; a checksum mismatch is reported before any decoding error.
MotionSet decode_payload(HashedSource& in, const Header& header, const std::string& source) {
  MotionSet set;
  try {
    set = decode_clips(in, header, source);
  } catch (const MotionFileError&) {
    if (in.failed()) throw;  // the file could not be read: not a question of its content
    in.drain();
    check_checksum(in, header, source);
    throw;
  }
  check_checksum(in, header, source);
  return set;
}

}  // namespace

std::uint64_t fnv1a64(const unsigned char* data, std::size_t size) { return fnv1a64_update(kFnv1a64Basis, data, size); }

std::vector<unsigned char> encode_motion_set(const MotionSet& set) {
  check_clips(set);
  std::vector<unsigned char> bytes(kHeaderBytes);
  bytes.reserve(kHeaderBytes + payload_bytes(set));
  BufferWriter payload(bytes);
  for (const MotionClip& c : set.clips) encode_clip(payload, c);
  const auto header = encode_header(set.clips.size(), payload);
  std::copy(header.begin(), header.end(), bytes.begin());
  return bytes;
}

MotionSet decode_motion_set(const std::vector<unsigned char>& bytes, const std::string& source) {
  const Header header = decode_header(bytes.data(), bytes.size(), source);
  MemorySource in(bytes.data() + kHeaderBytes, header.payload_size);
  return decode_payload(in, header, source);
}

void save_motion_set(const std::string& path, const MotionSet& set) {
  check_clips(set);
  const std::uint64_t size = kHeaderBytes + payload_bytes(set);
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw MotionFileError(path, 0, "expected a writable file, could not create '" + temporary + "'");
    // the header goes in last, when the payload's size and checksum are known
    const std::array<unsigned char, kHeaderBytes> placeholder{};
    out.write(reinterpret_cast<const char*>(placeholder.data()), kHeaderBytes);
    FileWriter payload(out);
    for (const MotionClip& c : set.clips) encode_clip(payload, c);
    const auto header = encode_header(set.clips.size(), payload);
    out.seekp(0);
    out.write(reinterpret_cast<const char*>(header.data()), kHeaderBytes);
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw MotionFileError(path, 0, "expected to write " + std::to_string(size) + " bytes, the write failed");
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
  InputFile file(path, std::uint64_t{1} << 32);
  unsigned char head[kHeaderBytes] = {};
  file.read(head, static_cast<std::size_t>(std::min<std::uint64_t>(file.size(), kHeaderBytes)));
  const Header header = decode_header(head, file.size(), path);
  FileSource in(file, header.payload_size);
  return decode_payload(in, header, path);
}

}  // namespace mpyr::humanoid
