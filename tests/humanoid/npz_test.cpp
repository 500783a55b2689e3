// AMASS .npz reader: fixtures in the AMASS layout written by the test itself (npy v1/v2, float32/
// float64, stored/deflate, numpy-style zip64 local headers) read back exactly; corrupt, truncated
// and mutated archives give MotionFileErrors that name the file and the entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "humanoid/npz.hpp"
#include "tests/humanoid/npz_fixture.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::humanoid {
namespace {

using test::amass_members;
using test::Bytes;
using test::npy;
using test::zip;
using test::ZipMember;

TEST(AmassNpz, SmplHFloat64StoredReadsBack) {
  const AmassMotion m = parse_amass_npz(zip(amass_members(4, 156, "<f8", false, false)), "clip.npz");
  EXPECT_EQ(m.source, "clip.npz");
  EXPECT_EQ(m.frame_count, 4);
  EXPECT_EQ(m.pose_width, 156);
  EXPECT_EQ(m.joint_count(), 52);
  ASSERT_EQ(m.poses.size(), 4u * 156u);
  ASSERT_EQ(m.trans.size(), 12u);
  // Fixture value of (frame 2, component 5): (2*156 + 5) % 509 = 317, (317 - 254) / 64.
  EXPECT_DOUBLE_EQ(m.poses[2 * 156 + 5], 63.0 / 64.0);
  // (frame 3, component 155): 623 % 509 = 114, (114 - 254) / 64.
  EXPECT_DOUBLE_EQ(m.poses[3 * 156 + 155], -140.0 / 64.0);
  // trans (frame 1, z): (1*3 + 2) = 5, (5 - 254) / 64.
  EXPECT_DOUBLE_EQ(m.trans[1 * 3 + 2], -249.0 / 64.0);
  EXPECT_DOUBLE_EQ(m.mocap_framerate, 120.0);
  ASSERT_EQ(m.betas.size(), 16u);
  EXPECT_DOUBLE_EQ(m.betas[15], (15 - 254) / 64.0);
}

TEST(AmassNpz, Float32DeflateZip64AndNpyV2ReadBack) {
  std::vector<ZipMember> members = amass_members(3, 156, "<f4", true, true);
  members.back().data = npy("<f4", {3, 156}, test::fixture_values(3, 156), 2);
  const AmassMotion m = parse_amass_npz(zip(members), "deflated.npz");
  EXPECT_EQ(m.frame_count, 3);
  EXPECT_DOUBLE_EQ(m.poses[2 * 156 + 5], 63.0 / 64.0);
  EXPECT_DOUBLE_EQ(m.trans[2], -252.0 / 64.0);
}

TEST(AmassNpz, SmplWithoutBetasAndFrameRateOfShapeOne) {
  const std::vector<ZipMember> members = {
      {"poses.npy", npy("<f8", {2, 72}, test::fixture_values(2, 72))},
      {"trans.npy", npy("<f8", {2, 3}, {0, 0, 0.9, 0.01, 0, 0.9})},
      {"mocap_framerate.npy", npy("<f8", {1}, {60.0})},
  };
  const AmassMotion m = parse_amass_npz(zip(members), "smpl.npz");
  EXPECT_EQ(m.pose_width, 72);
  EXPECT_EQ(m.joint_count(), 24);
  EXPECT_TRUE(m.betas.empty());
  EXPECT_DOUBLE_EQ(m.mocap_framerate, 60.0);
  EXPECT_DOUBLE_EQ(m.trans[3], 0.01);
}

TEST(AmassNpz, SmplXUsesMocapFrameRate) {
  const std::vector<ZipMember> members = {
      {"poses.npy", npy("<f4", {2, 165}, test::fixture_values(2, 165)), true},
      {"trans.npy", npy("<f4", {2, 3}, test::fixture_values(2, 3)), true},
      {"mocap_frame_rate.npy", npy("<f8", {}, {30.0})},
  };
  const AmassMotion m = parse_amass_npz(zip(members), "smplx.npz");
  EXPECT_EQ(m.pose_width, 165);
  EXPECT_DOUBLE_EQ(m.mocap_framerate, 30.0);
}

void expect_error(const Bytes& archive, const std::vector<std::string>& fragments) {
  try {
    parse_amass_npz(archive, "clip.npz");
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("clip.npz: ", 0), 0u) << message;
    for (const std::string& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

std::vector<ZipMember> with_member(std::vector<ZipMember> members, const std::string& name, Bytes data) {
  for (ZipMember& member : members)
    if (member.name == name) member.data = std::move(data);
  return members;
}

TEST(AmassNpzErrors, ArrayContents) {
  const auto base = amass_members(4, 156, "<f8", false, false);
  expect_error(zip(with_member(base, "poses.npy", npy("<f8", {4, 156}, test::fixture_values(4, 156), 1, true))),
               {"entry 'poses.npy'", "fortran_order False (C order), found True"});
  expect_error(zip(with_member(base, "poses.npy", npy(">f8", {4, 156}, test::fixture_values(4, 156)))),
               {"entry 'poses.npy'", "'>f8'", "big-endian"});
  expect_error(zip(with_member(base, "poses.npy", npy("<i8", {4, 156}, test::fixture_values(4, 156)))),
               {"expected dtype '<f4' or '<f8'", "'<i8'"});
  expect_error(zip(with_member(base, "poses.npy", npy("<f8", {4, 70}, test::fixture_values(4, 70)))),
               {"entry 'poses'", "(frames, 156)", "found (4, 70)"});
  expect_error(zip(with_member(base, "trans.npy", npy("<f8", {5, 3}, test::fixture_values(5, 3)))),
               {"entry 'trans'", "expected shape (4, 3)", "found (5, 3)"});
  std::vector<double> poses = test::fixture_values(4, 156);
  poses[200] = std::nan("");
  expect_error(zip(with_member(base, "poses.npy", npy("<f8", {4, 156}, poses))), {"finite values", "flat index 200"});
  expect_error(zip(with_member(base, "mocap_framerate.npy", npy("<f8", {}, {-1.0}))), {"frame rate in (0, 10000]"});
  expect_error(zip(with_member(base, "mocap_framerate.npy", npy("<f8", {2}, {1.0, 2.0}))), {"expected a scalar"});
  // Header shape says 4 frames, data holds 3.
  Bytes short_data = npy("<f8", {4, 156}, test::fixture_values(3, 156));
  expect_error(zip(with_member(base, "poses.npy", short_data)), {"expected 4992 data bytes", "found 3744"});
  Bytes bad_magic = npy("<f8", {4, 156}, test::fixture_values(4, 156));
  bad_magic[1] = 'X';
  expect_error(zip(with_member(base, "poses.npy", bad_magic)), {"entry 'poses.npy'", "magic"});
  Bytes no_shape = npy("<f8", {4, 156}, test::fixture_values(4, 156));
  const std::string dict(no_shape.begin() + 10, no_shape.begin() + 70);
  const std::size_t shape_at = dict.find("'shape'");
  ASSERT_NE(shape_at, std::string::npos);
  no_shape[10 + shape_at + 1] = 'S';
  expect_error(zip(with_member(base, "poses.npy", no_shape)), {"only the keys", "'Shape'"});
}

TEST(AmassNpzErrors, ArchiveStructure) {
  auto base = amass_members(4, 156, "<f8", false, false);
  std::vector<ZipMember> no_trans;
  for (const ZipMember& member : base)
    if (member.name != "trans.npy") no_trans.push_back(member);
  expect_error(zip(no_trans), {"expected an array 'trans'", "'poses.npy'"});
  const std::string text = "this is not a zip archive at all, but long enough";
  expect_error(Bytes(text.begin(), text.end()), {"end-of-central-directory"});
  expect_error(Bytes(10, 0), {"at least 22 bytes"});

  // A flipped byte inside stored poses data fails the CRC; inside deflate data, the inflate or CRC.
  Bytes stored = zip(base);
  stored[stored.size() / 2] ^= 0x40;
  expect_error(stored, {"CRC-32"});
  for (ZipMember& member : base) member.deflate = true;
  Bytes deflated = zip(base);
  const Bytes clean = deflated;
  deflated[deflated.size() / 2] ^= 0x40;
  try {
    parse_amass_npz(deflated, "clip.npz");
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(message.find("CRC-32") != std::string::npos || message.find("deflate") != std::string::npos ||
                message.find("after inflating") != std::string::npos)
        << message;
  }
  // Unsupported compression method (12, bzip2) in the first central directory entry.
  Bytes bzip = clean;
  const std::size_t central = bzip.size() - 22 - (bzip[bzip.size() - 10] | (bzip[bzip.size() - 9] << 8));
  ASSERT_EQ(bzip[central], 0x50);
  const std::size_t directory_offset = bzip[bzip.size() - 6] | (bzip[bzip.size() - 5] << 8) | (bzip[bzip.size() - 4] << 16);
  EXPECT_EQ(central, directory_offset);
  for (std::size_t at = directory_offset; at + 4 < bzip.size(); ++at)
    if (bzip[at] == 0x50 && bzip[at + 1] == 0x4b && bzip[at + 2] == 1 && bzip[at + 3] == 2) bzip[at + 10] = 12;
  expect_error(bzip, {"compression method 0 (stored) or 8 (deflate), found 12"});
  // A deflate member whose declared size is far beyond what its bytes can inflate to is refused
  // before anything is allocated.
  Bytes huge = clean;
  for (std::size_t at = directory_offset; at + 28 < huge.size(); ++at)
    if (huge[at] == 0x50 && huge[at + 1] == 0x4b && huge[at + 2] == 1 && huge[at + 3] == 2) huge[at + 27] = 0x01;  // ~16 MiB: under the size cap, far over 1032x
  expect_error(huge, {"deflated bytes", "corrupt sizes"});
}

// The reader is libzip underneath; its failures must still read as "file: what was expected".
TEST(AmassNpzErrors, TruncatedAndCorruptZipsNameWhatWasExpected) {
  const Bytes archive = zip(amass_members(4, 156, "<f8", false, false));
  // Cut in half: the end-of-central-directory record is gone.
  expect_error(Bytes(archive.begin(), archive.begin() + static_cast<long>(archive.size() / 2)),
               {"expected a zip end-of-central-directory record", "found none"});
  // The end record's central-directory offset pointing past the end of the file.
  Bytes moved = archive;
  for (int i = 0; i < 4; ++i) moved[moved.size() - 6 + i] = 0x7f;
  expect_error(moved, {"expected a consistent zip archive", "truncated or corrupt zip"});
  // A flipped byte in the stored data of 'trans.npy': the CRC names the entry and the value the
  // central directory promised.
  Bytes flipped = archive;
  const std::string marker = "trans.npy";
  const auto name_at = std::search(flipped.begin(), flipped.end(), marker.begin(), marker.end());
  ASSERT_NE(name_at, flipped.end());
  flipped[static_cast<std::size_t>(name_at - flipped.begin()) + marker.size() + 100] ^= 0x01;
  expect_error(flipped, {"entry 'trans.npy': expected CRC-32 0x", "(corrupt data)"});
  // An entry declared larger than the limit is refused before anything is read.
  NpzLimits small;
  small.max_entry_bytes = 1000;
  try {
    parse_amass_npz(archive, "clip.npz", small);
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    EXPECT_NE(std::string(error.what()).find("entry 'poses.npy': expected at most 1000 uncompressed bytes, found 5120"),
              std::string::npos)
        << error.what();
  }
}

TEST(AmassNpzErrors, EveryTruncationIsAClearError) {
  const Bytes archive = zip(amass_members(2, 72, "<f4", true, true));
  for (std::size_t length = 0; length < archive.size(); ++length) {
    try {
      parse_amass_npz(Bytes(archive.begin(), archive.begin() + static_cast<long>(length)), "cut.npz");
      ADD_FAILURE() << "truncation to " << length << " bytes parsed";
    } catch (const MotionFileError& error) {
      ASSERT_EQ(std::string(error.what()).rfind("cut.npz: ", 0), 0u) << error.what();
    }
  }
}

TEST(AmassNpzErrors, MutatedArchivesNeverEscape) {
  const Bytes seeds[2] = {zip(amass_members(2, 72, "<f4", false, false)), zip(amass_members(2, 72, "<f8", true, true))};
  std::mt19937_64 rng(99);
  int rejected = 0;
  for (int i = 0; i < 20'000; ++i) {
    Bytes archive = seeds[i % 2];
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) archive[rng() % archive.size()] = static_cast<unsigned char>(rng());
    try {
      const AmassMotion m = parse_amass_npz(std::move(archive), "fuzz.npz");
      ASSERT_EQ(m.poses.size(), static_cast<std::size_t>(m.frame_count * m.pose_width));
      ASSERT_EQ(m.trans.size(), static_cast<std::size_t>(m.frame_count * 3));
    } catch (const MotionFileError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 1000);  // CRCs catch most flips; some land in unread members or headers
}

TEST(AmassNpz, LoadsFromDisk) {
  const std::string path = mpyr::testing::temp_path("mpyr_npz_test", "fixture.npz");
  const Bytes archive = zip(amass_members(4, 156, "<f8", true, true));
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(archive.data()), static_cast<long>(archive.size()));
  const AmassMotion m = load_amass_npz(path);
  EXPECT_EQ(m.source, path);
  EXPECT_EQ(m.frame_count, 4);
  EXPECT_THROW(load_amass_npz("/nonexistent/clip.npz"), MotionFileError);
  NpzLimits tiny;
  tiny.max_file_bytes = 100;
  try {
    load_amass_npz(path, tiny);
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    EXPECT_NE(std::string(error.what()).find("at most 100 bytes"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace mpyr::humanoid
