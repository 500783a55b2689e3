// Trajectory format version 2: extra objects, scalar channels, labels and reference poses round
// trip exactly; version 1 is still written when no version-2 part is used and still read (also with
// the old checksum basis); damaged version-2 files fail with the path and the part being read.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "engine/mjcf_loader.hpp"
#include "engine/trajectory.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::engine {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) { return mpyr::testing::temp_path("mpyr_trajectory_format_test", name); }
using mpyr::testing::read_bytes;
using mpyr::testing::write_bytes;

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t basis = 14695981039346656037ull) {
  std::uint64_t h = basis;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Replaces the trailing checksum so a damaged file reaches the reader's structural checks.
std::string rechecksum(std::string bytes, std::uint64_t basis = 14695981039346656037ull) {
  bytes.resize(bytes.size() - 8);
  const std::uint64_t h = fnv1a64(bytes, basis);
  bytes.append(reinterpret_cast<const char*>(&h), 8);
  return bytes;
}

std::string read_error(const std::string& path) {
  try {
    read_trajectory(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

float value_at(size_t i) { return static_cast<float>(i) * 0.25f - 3.0f; }

// 3 bodies (world, root, child), 2 geoms, 2 envs, 4 frames, and every version-2 part.
Trajectory synthetic(bool with_version2_parts = true) {
  Trajectory t;
  t.frame_dt = 1.0 / 30.0;
  t.body_name = {"world", "root", "child"};
  t.body_parent = {-1, 0, 1};
  t.geoms.push_back({"torso", 1, GeomType::Capsule, {0.1f, 0.2f, 0}, {0, 0, 0.1f}, {1, 0, 0, 0}, {0.8f, 0.6f, 0.4f, 1}});
  t.geoms.push_back({"head", 2, GeomType::Sphere, {0.09f, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}, {1, 1, 1, 1}});
  t.env_count = 2;
  t.frame_count = 4;
  t.poses.resize(4 * 2 * 3 * 7);
  for (size_t i = 0; i < t.poses.size(); ++i) t.poses[i] = value_at(i);
  if (!with_version2_parts) return t;
  t.label = "speed task, seed 7";
  t.env_labels = {"env 0: level 1", "env 1: MoI"};
  TrajectoryObject target{"target", GeomType::Sphere, {0.05f, 0, 0}, {1, 0, 0, 0.5f}, {}};
  TrajectoryObject pillar{"strike", GeomType::Box, {0.2f, 0.2f, 0.9f}, {0.2f, 0.3f, 0.9f, 1}, {}};
  for (size_t i = 0; i < 4 * 2 * 7; ++i) {
    target.poses.push_back(value_at(i + 1000));
    pillar.poses.push_back(value_at(i + 2000));
  }
  t.objects = {target, pillar};
  TrajectoryChannel reward{"reward", {}}, level{"level", {}};
  for (size_t i = 0; i < 8; ++i) {
    reward.values.push_back(value_at(i + 3000));
    level.values.push_back(static_cast<float>(i % 3 + 1));
  }
  t.channels = {reward, level};
  TrajectoryReference ghost{"clip walk_01", {}};
  for (size_t i = 0; i < t.poses.size(); ++i) ghost.poses.push_back(value_at(i + 4000));
  t.references = {ghost};
  return t;
}

std::uint32_t stored_version(const std::string& bytes) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + 8, 4);
  return v;
}

TEST(TrajectoryFormat, Version2RoundTripIsExact) {
  const Trajectory t = synthetic();
  const std::string path = temp_path("v2.traj");
  write_trajectory(t, path);
  EXPECT_EQ(stored_version(read_bytes(path)), 2u);
  const Trajectory back = read_trajectory(path);
  EXPECT_EQ(back.frame_count, 4);
  EXPECT_EQ(back.env_count, 2);
  EXPECT_EQ(back.body_name, t.body_name);
  EXPECT_EQ(back.poses, t.poses);
  EXPECT_EQ(back.label, t.label);
  EXPECT_EQ(back.env_labels, t.env_labels);
  ASSERT_EQ(back.objects.size(), 2u);
  for (size_t o = 0; o < 2; ++o) {
    EXPECT_EQ(back.objects[o].name, t.objects[o].name);
    EXPECT_EQ(back.objects[o].type, t.objects[o].type);
    EXPECT_EQ(back.objects[o].size, t.objects[o].size);
    EXPECT_EQ(back.objects[o].rgba, t.objects[o].rgba);
    EXPECT_EQ(back.objects[o].poses, t.objects[o].poses);
  }
  ASSERT_EQ(back.channels.size(), 2u);
  EXPECT_EQ(back.channels[0].name, "reward");
  EXPECT_EQ(back.channels[0].values, t.channels[0].values);
  EXPECT_EQ(back.channels[1].values, t.channels[1].values);
  ASSERT_EQ(back.references.size(), 1u);
  EXPECT_EQ(back.references[0].name, "clip walk_01");
  EXPECT_EQ(back.references[0].poses, t.references[0].poses);
  // Accessors index [frame][env][...] as documented.
  EXPECT_EQ(back.channel_value(0, 3, 1), value_at(3000 + 3 * 2 + 1));
  EXPECT_EQ(back.object_pose(1, 2, 1)[0], value_at(2000 + (2 * 2 + 1) * 7));
  EXPECT_EQ(back.reference_pose(0, 1, 0, 2)[3], value_at(4000 + ((1 * 2 + 0) * 3 + 2) * 7 + 3));
  EXPECT_EQ(back.find_channel("level"), 1);
  EXPECT_EQ(back.find_channel("nope"), -1);
}

TEST(TrajectoryFormat, WithoutVersion2PartsVersion1IsWrittenAndRead) {
  const std::string path = temp_path("v1.traj");
  write_trajectory(synthetic(false), path);
  const std::string bytes = read_bytes(path);
  EXPECT_EQ(stored_version(bytes), 1u);
  EXPECT_EQ(read_trajectory(path).poses, synthetic(false).poses);
  // Files from before the checksum fix (offset basis with its last digit dropped) still read.
  write_bytes(path, rechecksum(bytes, 1469598103934665603ull));
  EXPECT_EQ(read_trajectory(path).poses, synthetic(false).poses);
  // ... but only as version 1: a version-2 file has no legacy excuse.
  write_trajectory(synthetic(), path);
  write_bytes(path, rechecksum(read_bytes(path), 1469598103934665603ull));
  EXPECT_NE(read_error(path).find("checksum"), std::string::npos);
}

TEST(TrajectoryFormat, RecorderAddsChannelsAndLabels) {
  const Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  TrajectoryRecorder recorder(model, 2, 0.1);
  recorder.set_label("pd hold");
  recorder.set_env_labels({"a", "b"});
  const std::vector<float> reward{0.5f, 0.25f};
  recorder.capture_channel("reward", reward);
  recorder.capture_channel("reward", reward);
  EXPECT_THROW(recorder.capture_channel("reward", std::vector<float>{1.0f}), std::invalid_argument);
  ASSERT_EQ(recorder.trajectory().channels.size(), 1u);
  EXPECT_EQ(recorder.trajectory().channels[0].values.size(), 4u);
  // Two channel frames but no pose frames: the writer refuses, naming the channel.
  try {
    recorder.write(temp_path("inconsistent.traj"));
    FAIL() << "inconsistent trajectory written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("channel 'reward'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("inconsistent.traj"), std::string::npos) << e.what();
  }
}

class DamagedVersion2 : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = temp_path("good_v2.traj");
    write_trajectory(synthetic(), path);
    good = read_bytes(path);
  }
  void expect_rejected(const std::string& bytes, const std::string& problem) {
    const std::string path = temp_path("damaged_v2.traj");
    write_bytes(path, bytes);
    const std::string message = read_error(path);
    ASSERT_FALSE(message.empty()) << "accepted, expected an error about '" << problem << "'";
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << "expected '" << problem << "' in: " << message;
  }
  std::string good;
};

TEST_F(DamagedVersion2, TruncatedEverywhereWithoutChecksumFix) {
  for (size_t keep = 0; keep < good.size(); keep += 37) {
    const std::string path = temp_path("cut.traj");
    write_bytes(path, good.substr(0, keep));
    const std::string message = read_error(path);
    ASSERT_FALSE(message.empty()) << "kept " << keep;
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
}

TEST_F(DamagedVersion2, TruncatedSectionsNameWhatWasBeingRead) {
  // With a valid checksum the reader must find the short section itself.
  const size_t checksum = 8;
  const size_t ghost_bytes = synthetic().poses.size() * 4;
  expect_rejected(rechecksum(good.substr(0, good.size() - checksum - ghost_bytes / 2) + std::string(8, '\0')),
                  "truncated (reading reference 'clip walk_01' poses");
  expect_rejected(rechecksum(good.substr(0, good.size() - checksum - ghost_bytes - 20) + std::string(8, '\0')),
                  "version 2 trajectory is truncated");
}

TEST_F(DamagedVersion2, TrailingBytes) {
  std::string bytes = good.substr(0, good.size() - 8) + "junk" + std::string(8, '\0');
  expect_rejected(rechecksum(bytes), "4 unexpected bytes");
}

TEST_F(DamagedVersion2, UnknownVersionAndBadFields) {
  std::string v3 = good;
  const std::uint32_t three = 3;
  std::memcpy(v3.data() + 8, &three, 4);
  expect_rejected(rechecksum(v3), "version 3, expected 1 or 2");

  // The object type byte follows the object's name; 0 (plane) is not a valid object.
  std::string plane = good;
  const size_t at = plane.find("target") + 6;
  ASSERT_EQ(plane[at], static_cast<char>(GeomType::Sphere));
  plane[at] = 0;
  expect_rejected(rechecksum(plane), "object 'target' type 0");

  // The env label count sits just before the first env label's length.
  std::string labels = good;
  const size_t label_at = labels.find("env 0: level 1") - 2 - 4;
  const std::uint32_t five = 5;
  std::memcpy(labels.data() + label_at, &five, 4);
  expect_rejected(rechecksum(labels), "env label count 5, expected 0 or the env count 2");
}

TEST(TrajectoryFormat, NotATrajectory) {
  const std::string path = temp_path("png.traj");
  write_bytes(path, "\x89PNG\r\n\x1a\n0000000000000000000000");
  EXPECT_NE(read_error(path).find("bad magic"), std::string::npos);
  EXPECT_NE(read_error(path).find(path), std::string::npos);
}

}  // namespace
}  // namespace mpyr::engine
