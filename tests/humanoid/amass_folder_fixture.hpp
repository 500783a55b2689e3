// Test-only AMASS-like folder: two datasets of sub-folders holding SMPL-H (156) and SMPL (72)
// .npz files at 120, 60 and 50 Hz, plus four files the import must skip (a corrupt zip, no
// `poses`, zero frames, 99 pose columns) and a text file it must ignore. Shared by the library
// test and the command-line test's writer (amass_folder_writer.cpp).
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/humanoid/npz_fixture.hpp"

namespace mpyr::humanoid::test {

struct AmassFixtureClip {
  std::string name;  // path relative to the folder, without extension
  int frames_at_30hz;
};

// A smooth clip: root walking along x at 0.9 m, every joint swaying a few degrees.
inline std::vector<ZipMember> amass_clip_members(int frames, int width, double fps,
                                                 bool body_shape) {
  std::vector<double> poses, trans;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    for (int k = 0; k < width; ++k)
      poses.push_back((k == 0 ? 1.5708 : 0.0) + 0.05 * std::sin(3.0 * t + k));
    trans.insert(trans.end(), {0.8 * t, 0.02 * std::sin(2.0 * t), 0.9});
  }
  std::vector<ZipMember> members = {
      {"trans.npy", npy("<f8", {frames, 3}, trans), true, true},
      {"poses.npy", npy("<f8", {frames, width}, poses), true, true},
      {"mocap_framerate.npy", npy("<f8", {}, {fps}), true, true},
  };
  if (body_shape) {
    members.push_back({"gender.npy", npy("<U4", {}, {0}), true, true});
    members.push_back({"betas.npy", npy("<f8", {16}, fixture_values(1, 16)), true, true});
  }
  return members;
}

inline void write_file(const std::filesystem::path& path, const Bytes& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// The clips that import, in sorted order, with their frame counts at the default 30 Hz.
inline std::vector<AmassFixtureClip> amass_folder_clips() {
  return {{"ACCAD/Male1/Walk_poses", 13}, {"CMU/01/01_01_poses", 16}, {"CMU/01/01_02_poses", 16}};
}

// The files that are skipped, in sorted order, with a fragment of each reason.
inline std::vector<std::pair<std::string, std::string>> amass_folder_skipped() {
  return {{"ACCAD/Male1/bad_zip.npz", "end-of-central-directory"},
          {"CMU/02/empty_poses.npz", "expected 1 to 10000000 frames, found 0"},
          {"CMU/02/no_poses.npz", "expected an array 'poses'"},
          {"CMU/02/wide_poses.npz", "found (10, 99)"}};
}

inline void write_amass_folder(const std::filesystem::path& dir) {
  // 48 / 120 s = 0.4 s -> 13 frames at 30 Hz; 30 / 60 and 25 / 50 s = 0.5 s -> 16 frames.
  write_file(dir / "ACCAD/Male1/Walk_poses.npz", zip(amass_clip_members(49, 156, 120.0, true)));
  write_file(dir / "CMU/01/01_01_poses.npz", zip(amass_clip_members(31, 72, 60.0, false)));
  write_file(dir / "CMU/01/01_02_poses.NPZ", zip(amass_clip_members(26, 156, 50.0, false)));
  const std::string garbage = "PK\x03\x04 this is not a zip archive, only its first four bytes";
  write_file(dir / "ACCAD/Male1/bad_zip.npz", Bytes(garbage.begin(), garbage.end()));
  write_file(dir / "CMU/02/empty_poses.npz", zip(amass_clip_members(0, 156, 120.0, true)));
  std::vector<ZipMember> no_poses = amass_clip_members(10, 156, 120.0, true);
  no_poses.erase(no_poses.begin() + 1);
  write_file(dir / "CMU/02/no_poses.npz", zip(no_poses));
  write_file(dir / "CMU/02/wide_poses.npz", zip(amass_clip_members(10, 99, 120.0, false)));
  const std::string notes = "not a motion file\n";
  write_file(dir / "CMU/02/notes.txt", Bytes(notes.begin(), notes.end()));
}

}  // namespace mpyr::humanoid::test
