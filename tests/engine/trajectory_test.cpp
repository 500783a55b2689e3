// Trajectory files: what TrajectoryRecorder captures, the write/read round trip, and that every
// damaged file (missing, wrong magic, wrong version, truncated, corrupted, inconsistent sizes) is
// rejected with an error naming the path and the problem. Damaged files with a valid checksum are
// built from the documented layout (docs/trajectory-format.md), FNV-1a computed here.
#include "engine/trajectory.hpp"
#include "tests/support/temp_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) { return mpyr::testing::temp_path("mpyr_trajectory_test", name); }
using mpyr::testing::read_bytes;
using mpyr::testing::write_bytes;

// FNV-1a 64 as specified (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
// The basis the writer used before commit c53a652: the standard one with its last digit dropped
// (a typo that FileChecksumIsFnv1a64AsDocumented caught). Version-1 files sealed with it are
// still accepted by the reader.
constexpr std::uint64_t kTruncatedOffsetBasis = 1469598103934665603ull;

std::uint64_t fnv1a64(const std::string& bytes, std::uint64_t basis = kFnvOffsetBasis) {
  std::uint64_t h = basis;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t stored_checksum(const std::string& bytes) {
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  return stored;
}

// Replaces the trailing checksum with the right one for the (edited) content, with the basis the
// writer used for `reference` (a file it wrote), so that these tests reach the reader's other
// checks whichever basis that is.
std::string with_checksum(std::string bytes, const std::string& reference) {
  const std::string content = reference.substr(0, reference.size() - 8);
  const std::uint64_t basis = fnv1a64(content, kTruncatedOffsetBasis) == stored_checksum(reference)
                                  ? kTruncatedOffsetBasis
                                  : kFnvOffsetBasis;
  bytes.resize(bytes.size() - 8);
  const std::uint64_t h = fnv1a64(bytes, basis);
  bytes.append(reinterpret_cast<const char*>(&h), 8);
  return bytes;
}

template <class T>
void poke(std::string& bytes, size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}

// Offsets from the documented header: magic[8], version u32, four u32 counts, frame_dt f64.
constexpr size_t kVersionOffset = 8, kBodyCountOffset = 12, kEnvCountOffset = 20,
                 kFrameCountOffset = 24;

// Reads `path` and returns the error message (empty if it read fine).
std::string read_error(const std::string& path) {
  try {
    read_trajectory(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

struct Recorded {
  Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  Trajectory trajectory;
  std::vector<std::vector<double>> root_pose;  // per frame, env 0 and 1: pelvis qpos (7 each)
};

// 4 envs of the stability scenario, the first 2 recorded for 6 frames, one per step.
const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded out;
    Simulator<float> sim(out.model, StepConfig{});
    auto state = sim.make_state(4);
    TrajectoryRecorder recorder(sim.model(), 2, 1.0 / 120.0);
    const PdScenario scenario;
    for (int s = 0; s < 6; ++s) {
      update_pd_targets(sim.model(), scenario, state);
      sim.step(state);
      recorder.capture(state);
      std::vector<double> pose;
      for (int e = 0; e < 2; ++e)
        for (int i = 0; i < 7; ++i) pose.push_back(state.q(i, e));
      out.root_pose.push_back(pose);
    }
    out.trajectory = recorder.trajectory();
    return out;
  }();
  return r;
}

TEST(Trajectory, RecorderCapturesBodiesGeomsAndRootPoses) {
  const Recorded& r = recorded();
  const Trajectory& t = r.trajectory;
  const Model& m = r.model;
  EXPECT_EQ(t.frame_count, 6);
  EXPECT_EQ(t.env_count, 2);
  EXPECT_DOUBLE_EQ(t.frame_dt, 1.0 / 120.0);
  ASSERT_EQ(t.body_name, m.body_name);
  EXPECT_EQ(t.body_parent, m.body_parent);
  ASSERT_EQ(static_cast<int>(t.geoms.size()), m.ngeom());
  for (int g = 0; g < m.ngeom(); ++g) {
    EXPECT_EQ(t.geoms[g].name, m.geom_name[g]);
    EXPECT_EQ(t.geoms[g].body, m.geom_body[g]);
    EXPECT_EQ(t.geoms[g].type, m.geom_type[g]);
    for (int k = 0; k < 3; ++k)
      EXPECT_FLOAT_EQ(t.geoms[g].size[k], static_cast<float>(m.geom_size[g][k]));
  }
  ASSERT_EQ(t.poses.size(), size_t{6} * 2 * m.nbody() * 7);
  const int pelvis = m.find_body("Pelvis");
  ASSERT_GT(pelvis, 0);
  for (int f = 0; f < t.frame_count; ++f) {
    for (int e = 0; e < 2; ++e) {
      // The world body sits at the origin, unrotated.
      const float* world = t.pose(f, e, 0);
      for (int k = 0; k < 7; ++k) EXPECT_EQ(world[k], k == 3 ? 1.0f : 0.0f) << "frame " << f;
      // The pelvis frame is the free joint's pose: qpos (x y z qw qx qy qz) of that env.
      const float* p = t.pose(f, e, pelvis);
      for (int k = 0; k < 7; ++k)
        EXPECT_NEAR(p[k], r.root_pose[f][7 * e + k], 1e-6) << "frame " << f << " env " << e;
    }
  }
  // Frames differ: the humanoid moves between steps.
  EXPECT_NE(t.pose(0, 0, pelvis)[2], t.pose(5, 0, pelvis)[2]);
}

TEST(Trajectory, WriteReadRoundTripIsExact) {
  const Trajectory& t = recorded().trajectory;
  const std::string path = temp_path("round_trip.traj");
  write_trajectory(t, path);
  EXPECT_FALSE(fs::exists(path + ".tmp")) << "temporary file left behind";
  const Trajectory back = read_trajectory(path);
  EXPECT_EQ(back.frame_dt, t.frame_dt);
  EXPECT_EQ(back.env_count, t.env_count);
  EXPECT_EQ(back.frame_count, t.frame_count);
  EXPECT_EQ(back.body_name, t.body_name);
  EXPECT_EQ(back.body_parent, t.body_parent);
  ASSERT_EQ(back.geoms.size(), t.geoms.size());
  for (size_t g = 0; g < t.geoms.size(); ++g) {
    EXPECT_EQ(back.geoms[g].name, t.geoms[g].name);
    EXPECT_EQ(back.geoms[g].body, t.geoms[g].body);
    EXPECT_EQ(back.geoms[g].type, t.geoms[g].type);
    EXPECT_EQ(back.geoms[g].size, t.geoms[g].size);
    EXPECT_EQ(back.geoms[g].pos, t.geoms[g].pos);
    EXPECT_EQ(back.geoms[g].quat, t.geoms[g].quat);
    EXPECT_EQ(back.geoms[g].rgba, t.geoms[g].rgba);
  }
  ASSERT_EQ(back.poses.size(), t.poses.size());
  EXPECT_EQ(std::memcmp(back.poses.data(), t.poses.data(), t.poses.size() * sizeof(float)), 0);

  // Through the recorder's own writer, and a second write over the first replaces it.
  TrajectoryRecorder empty(recorded().model, 3, 0.5);
  empty.write(path);
  const Trajectory none = read_trajectory(path);
  EXPECT_EQ(none.frame_count, 0);
  EXPECT_EQ(none.env_count, 3);
  EXPECT_EQ(none.frame_dt, 0.5);
  EXPECT_TRUE(none.poses.empty());
}

// docs/trajectory-format.md: sizes, magic and "checksum u64: FNV-1a 64 of every byte before it".
TEST(Trajectory, FileChecksumIsFnv1a64AsDocumented) {
  const Trajectory& t = recorded().trajectory;
  const std::string path = temp_path("layout.traj");
  write_trajectory(t, path);
  size_t expected = 8 + 4 + 4 * 4 + 8;
  for (const auto& name : t.body_name) expected += 2 + name.size() + 4;
  for (const auto& g : t.geoms) expected += 2 + g.name.size() + 4 + 1 + 4 * (3 + 3 + 4 + 4);
  expected += t.poses.size() * 4 + 8;
  const std::string bytes = read_bytes(path);
  EXPECT_EQ(bytes.size(), expected);
  EXPECT_EQ(bytes.substr(0, 8), "MPYRTRAJ");
  EXPECT_EQ(stored_checksum(bytes), fnv1a64(bytes.substr(0, bytes.size() - 8)))
      << "the checksum is not FNV-1a 64 with the standard offset basis";
}

class DamagedTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    good_path = temp_path("good.traj");
    write_trajectory(recorded().trajectory, good_path);
    good = read_bytes(good_path);
    ASSERT_GT(good.size(), 100u);
  }
  // Writes `bytes` under `name` and expects read_trajectory to fail naming the path and `problem`.
  void expect_rejected(const std::string& name, const std::string& bytes,
                       const std::string& problem) {
    const std::string path = temp_path(name);
    write_bytes(path, bytes);
    const std::string message = read_error(path);
    EXPECT_FALSE(message.empty()) << name << " was accepted";
    EXPECT_NE(message.find(path), std::string::npos)
        << "message does not name the file: " << message;
    EXPECT_NE(message.find(problem), std::string::npos)
        << "message does not say '" << problem << "': " << message;
  }
  std::string good_path, good;
};

TEST_F(DamagedTrajectory, MissingFile) {
  const std::string path = temp_path("does_not_exist.traj");
  fs::remove(path);
  const std::string message = read_error(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
}

TEST_F(DamagedTrajectory, WrongMagic) {
  std::string bytes = good;
  bytes[0] = 'X';
  expect_rejected("bad_magic.traj", with_checksum(bytes, good), "magic");
  expect_rejected("empty.traj", "", "magic");
  expect_rejected("text.traj", "hello, this is not a trajectory\n", "magic");
}

TEST_F(DamagedTrajectory, WrongVersion) {
  std::string bytes = good;
  poke<std::uint32_t>(bytes, kVersionOffset, 7);
  expect_rejected("version7.traj", with_checksum(bytes, good), "version 7");
  // A version-2 header on a version-1 body: the version-2 parts after the poses are missing.
  std::string v2 = good;
  poke<std::uint32_t>(v2, kVersionOffset, 2);
  expect_rejected("version2.traj", with_checksum(v2, good), "truncated");
}

TEST_F(DamagedTrajectory, TruncatedAnywhere) {
  // Cut inside the header, the body table, the geoms, the poses and the checksum.
  for (size_t keep : {size_t{8}, size_t{12}, size_t{30}, size_t{200}, good.size() / 2,
                      good.size() - 9, good.size() - 1}) {
    const std::string message = [&] {
      const std::string path = temp_path("truncated.traj");
      write_bytes(path, good.substr(0, keep));
      return read_error(path);
    }();
    EXPECT_NE(message.find(temp_path("truncated.traj")), std::string::npos)
        << keep << ": " << message;
    const bool says_what = message.find("truncated") != std::string::npos ||
                           message.find("checksum") != std::string::npos;
    EXPECT_TRUE(says_what) << "kept " << keep << " bytes: " << message;
  }
}

TEST_F(DamagedTrajectory, FlippedBitFailsTheChecksum) {
  for (size_t at : {size_t{9}, size_t{40}, good.size() / 2, good.size() - 12}) {
    std::string bytes = good;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x10);
    expect_rejected("flipped.traj", bytes, "checksum");
  }
}

TEST_F(DamagedTrajectory, SizesInconsistentWithContent) {
  // Valid checksum, but the counts do not describe the bytes that follow.
  std::string more_frames = good;
  poke<std::uint32_t>(more_frames, kFrameCountOffset,
                      static_cast<std::uint32_t>(recorded().trajectory.frame_count + 1));
  expect_rejected("more_frames.traj", with_checksum(more_frames, good), "expected");

  std::string fewer_envs = good;
  poke<std::uint32_t>(fewer_envs, kEnvCountOffset, 1);
  expect_rejected("fewer_envs.traj", with_checksum(fewer_envs, good), "expected");

  std::string many_bodies = good;
  poke<std::uint32_t>(many_bodies, kBodyCountOffset, 100000);
  expect_rejected("many_bodies.traj", with_checksum(many_bodies, good), "truncated");
}

TEST_F(DamagedTrajectory, LegacyChecksumBasisOfVersion1IsStillRead) {
  std::string legacy = good.substr(0, good.size() - 8);
  const std::uint64_t h = fnv1a64(legacy, kTruncatedOffsetBasis);
  legacy.append(reinterpret_cast<const char*>(&h), 8);
  const std::string path = temp_path("legacy.traj");
  write_bytes(path, legacy);
  EXPECT_EQ(read_error(path), "");
  // But not with any other wrong checksum.
  std::string wrong = legacy;
  wrong[wrong.size() - 1] = static_cast<char>(wrong[wrong.size() - 1] ^ 1);
  write_bytes(path, wrong);
  EXPECT_NE(read_error(path).find("checksum"), std::string::npos);
}

TEST(Trajectory, WriteToMissingDirectoryNamesThePath) {
  const std::string path = temp_path("no_such_dir") + "/sub/out.traj";
  try {
    write_trajectory(recorded().trajectory, path);
    FAIL() << "write into a missing directory succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mpyr::engine
