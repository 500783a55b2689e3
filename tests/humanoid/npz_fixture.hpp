// Test-only writers of .npy arrays and zip archives (stored or raw-deflate members, optionally with
// the zip64 local headers numpy's np.savez writes), for AMASS-layout fixtures built in the tests.
#pragma once

#include <zlib.h>

#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpyr::humanoid::test {

using Bytes = std::vector<unsigned char>;

inline void put_le(Bytes& out, std::uint64_t value, int width) {
  for (int i = 0; i < width; ++i) out.push_back(static_cast<unsigned char>(value >> (8 * i)));
}

// An .npy file: header dict padded so the data starts at a multiple of 64, as numpy does.
// `descr` "<f4" or "<f8" encodes `values`; any other descr writes raw bytes of value 0.
inline Bytes npy(const std::string& descr, const std::vector<std::int64_t>& shape, const std::vector<double>& values,
                 int version = 1, bool fortran_order = false) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran_order ? "True" : "False") + ", 'shape': (";
  for (std::size_t i = 0; i < shape.size(); ++i) dict += (i ? ", " : "") + std::to_string(shape[i]);
  dict += shape.size() == 1 ? ",), }" : "), }";
  const std::size_t preamble = version == 1 ? 10 : 12;
  while ((preamble + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  Bytes out = {0x93, 'N', 'U', 'M', 'P', 'Y', static_cast<unsigned char>(version), 0};
  put_le(out, dict.size(), version == 1 ? 2 : 4);
  out.insert(out.end(), dict.begin(), dict.end());
  for (const double v : values) {
    if (descr == "<f4") {
      put_le(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)), 4);
    } else if (descr == "<f8") {
      put_le(out, std::bit_cast<std::uint64_t>(v), 8);
    } else {
      put_le(out, 0, 4);
    }
  }
  return out;
}

struct ZipMember {
  std::string name;
  Bytes data;
  bool deflate = false;
  bool zip64_local = false;  // numpy-style: local sizes 0xFFFFFFFF plus a zip64 extra field
};

inline Bytes raw_deflate(const Bytes& data) {
  z_stream stream{};
  if (deflateInit2(&stream, 6, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("deflateInit2");
  Bytes out(deflateBound(&stream, static_cast<uLong>(data.size())) + 16);
  stream.next_in = const_cast<Bytef*>(data.data());
  stream.avail_in = static_cast<uInt>(data.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  if (deflate(&stream, Z_FINISH) != Z_STREAM_END) throw std::runtime_error("deflate");
  out.resize(stream.total_out);
  deflateEnd(&stream);
  return out;
}

inline Bytes zip(const std::vector<ZipMember>& members) {
  Bytes out, directory;
  for (const ZipMember& member : members) {
    const Bytes payload = member.deflate ? raw_deflate(member.data) : member.data;
    const auto crc = static_cast<std::uint32_t>(crc32(0L, member.data.data(), static_cast<uInt>(member.data.size())));
    const std::uint16_t method = member.deflate ? 8 : 0;
    const std::uint64_t offset = out.size();
    put_le(out, 0x04034b50, 4);
    put_le(out, member.zip64_local ? 45 : 20, 2);
    put_le(out, 0, 2);  // flags
    put_le(out, method, 2);
    put_le(out, 0, 4);  // time, date
    put_le(out, crc, 4);
    put_le(out, member.zip64_local ? 0xFFFFFFFF : payload.size(), 4);
    put_le(out, member.zip64_local ? 0xFFFFFFFF : member.data.size(), 4);
    put_le(out, member.name.size(), 2);
    put_le(out, member.zip64_local ? 20 : 0, 2);
    out.insert(out.end(), member.name.begin(), member.name.end());
    if (member.zip64_local) {
      put_le(out, 0x0001, 2);
      put_le(out, 16, 2);
      put_le(out, member.data.size(), 8);
      put_le(out, payload.size(), 8);
    }
    out.insert(out.end(), payload.begin(), payload.end());

    put_le(directory, 0x02014b50, 4);
    put_le(directory, 20, 2);
    put_le(directory, member.zip64_local ? 45 : 20, 2);
    put_le(directory, 0, 2);
    put_le(directory, method, 2);
    put_le(directory, 0, 4);
    put_le(directory, crc, 4);
    put_le(directory, payload.size(), 4);
    put_le(directory, member.data.size(), 4);
    put_le(directory, member.name.size(), 2);
    put_le(directory, 0, 2);  // extra
    put_le(directory, 0, 2);  // comment
    put_le(directory, 0, 2);  // disk
    put_le(directory, 0, 2);  // internal attributes
    put_le(directory, 0, 4);  // external attributes
    put_le(directory, offset, 4);
    directory.insert(directory.end(), member.name.begin(), member.name.end());
  }
  const std::uint64_t directory_offset = out.size();
  out.insert(out.end(), directory.begin(), directory.end());
  put_le(out, 0x06054b50, 4);
  put_le(out, 0, 4);
  put_le(out, members.size(), 2);
  put_le(out, members.size(), 2);
  put_le(out, directory.size(), 4);
  put_le(out, directory_offset, 4);
  put_le(out, 0, 2);
  return out;
}

// Value k of frame f of an AMASS fixture array: distinct, sign-varying, exactly representable in
// float32 (multiples of 1/64 below 2^17), so float32 and float64 fixtures hold the same numbers.
inline double fixture_value(int f, int k, int width) { return ((f * width + k) % 509 - 254) / 64.0; }

inline std::vector<double> fixture_values(int frames, int width) {
  std::vector<double> v;
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < width; ++k) v.push_back(fixture_value(f, k, width));
  return v;
}

// An AMASS SMPL-H file as np.savez writes it: poses, trans, betas, mocap_framerate, plus members
// the reader must skip (gender as a unicode string, dmpls).
inline std::vector<ZipMember> amass_members(int frames, int width, const std::string& descr, bool deflate, bool zip64) {
  std::vector<ZipMember> members = {
      {"trans.npy", npy(descr, {frames, 3}, fixture_values(frames, 3)), deflate, zip64},
      {"gender.npy", npy("<U4", {}, {0}), deflate, zip64},
      {"mocap_framerate.npy", npy("<f8", {}, {120.0}), deflate, zip64},
      {"betas.npy", npy(descr, {16}, fixture_values(1, 16)), deflate, zip64},
      {"dmpls.npy", npy(descr, {frames, 8}, fixture_values(frames, 8)), deflate, zip64},
      {"poses.npy", npy(descr, {frames, width}, fixture_values(frames, width)), deflate, zip64},
  };
  return members;
}

}  // namespace mpyr::humanoid::test
