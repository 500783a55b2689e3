// Folder import (humanoid/motion_folder_import.hpp) of a generated AMASS-like folder: sorted,
// relative clip names, frame counts after resampling from 120 / 60 / 50 Hz, the four bad files
// skipped with their reasons while the others import, and the same set at one and two threads.
#include "humanoid/motion_folder_import.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "humanoid/motion_library.hpp"
#include "humanoid/motion_set_file.hpp"
#include "tests/humanoid/amass_folder_fixture.hpp"
#include "tests/humanoid/motion_fixtures.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::humanoid {
namespace {

namespace fs = std::filesystem;

// The fixture folder, written once per test process.
const fs::path& amass_folder() {
  static const fs::path dir = [] {
    const fs::path path =
        fs::path(mpyr::testing::temp_path("mpyr_motion_folder_import_test", "amass"));
    fs::remove_all(path);
    test::write_amass_folder(path);
    return path;
  }();
  return dir;
}

TEST(MotionFolderImport, FindsSortedFilesNamedByRelativePath) {
  const std::vector<MotionInput> inputs = find_motion_files(amass_folder().string());
  const std::vector<std::string> names = {
      "ACCAD/Male1/Walk_poses", "ACCAD/Male1/bad_zip", "CMU/01/01_01_poses", "CMU/01/01_02_poses",
      "CMU/02/empty_poses",     "CMU/02/no_poses",     "CMU/02/wide_poses"};
  ASSERT_EQ(inputs.size(), names.size());  // notes.txt is not a motion file
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(inputs[i].name, names[i]);
    EXPECT_EQ(fs::path(inputs[i].path).parent_path().parent_path().parent_path(), amass_folder())
        << inputs[i].path;
  }
  // A trailing separator names the clips the same.
  const std::vector<MotionInput> slash = find_motion_files(amass_folder().string() + "/");
  ASSERT_EQ(slash.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(slash[i].name, names[i]);
  EXPECT_THROW(find_motion_files((amass_folder() / "missing").string()), fs::filesystem_error);
}

TEST(MotionFolderImport, ImportsGoodFilesAndListsTheOthers) {
  const MotionImportResult result = import_motion_folder(
      amass_folder().string(), testing::humanoid_skeleton(), ImportOptions{}, 2);
  const std::vector<test::AmassFixtureClip> clips = test::amass_folder_clips();
  ASSERT_EQ(result.set.clips.size(), clips.size());
  for (std::size_t i = 0; i < clips.size(); ++i) {
    const MotionClip& clip = result.set.clips[i];
    EXPECT_EQ(clip.name, clips[i].name);
    EXPECT_EQ(clip.frame_count, clips[i].frames_at_30hz) << clip.name;
    EXPECT_DOUBLE_EQ(clip.fps, kDefaultMotionFps);
    EXPECT_EQ(fs::path(clip.source).parent_path().parent_path().parent_path(), amass_folder())
        << clip.source;
  }
  const auto skipped = test::amass_folder_skipped();
  ASSERT_EQ(result.skipped.size(), skipped.size());
  for (std::size_t i = 0; i < skipped.size(); ++i) {
    EXPECT_EQ(result.skipped[i].path, (amass_folder() / skipped[i].first).string());
    EXPECT_NE(result.skipped[i].reason.find(skipped[i].second), std::string::npos)
        << result.skipped[i].reason;
    // The reason is the exception message, which names the file.
    EXPECT_EQ(result.skipped[i].reason.rfind(result.skipped[i].path + ": ", 0), 0u)
        << result.skipped[i].reason;
  }
  EXPECT_TRUE(result.ignored_body_shape);  // Walk_poses has gender and betas
  // The set is a valid motion-set file and reads back with its '/'-separated names.
  const MotionSet back = decode_motion_set(encode_motion_set(result.set), "folder");
  ASSERT_EQ(back.clips.size(), clips.size());
  EXPECT_EQ(back.clips[0].name, "ACCAD/Male1/Walk_poses");
  const MotionLibrary library(back, testing::humanoid_model());
  EXPECT_EQ(library.clip_count(), 3);
}

TEST(MotionFolderImport, SameSetAtOneAndTwoThreads) {
  std::vector<long> progress;
  const std::vector<MotionInput> inputs = find_motion_files(amass_folder().string());
  const MotionImportResult one =
      import_motion_files(inputs, testing::humanoid_skeleton(), ImportOptions{}, 1,
                          [&](long done) { progress.push_back(done); });
  const MotionImportResult two =
      import_motion_files(inputs, testing::humanoid_skeleton(), ImportOptions{}, 2);
  EXPECT_EQ(encode_motion_set(one.set), encode_motion_set(two.set));
  EXPECT_EQ(skipped_files_tsv(one.skipped), skipped_files_tsv(two.skipped));
  EXPECT_EQ(progress, (std::vector<long>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(MotionFolderImport, BodyShapeNoteOnlyWithBetasOrGender) {
  const MotionImportResult smpl =
      import_motion_files({motion_file_input((amass_folder() / "CMU/01/01_01_poses.npz").string())},
                          testing::humanoid_skeleton(), ImportOptions{}, 1);
  ASSERT_EQ(smpl.set.clips.size(), 1u);
  EXPECT_EQ(smpl.set.clips[0].name, "01_01_poses");  // a file given directly is named by its stem
  EXPECT_FALSE(smpl.ignored_body_shape);
  // Skipped files do not count: no_poses has gender and betas but fails.
  const MotionImportResult failed =
      import_motion_files({motion_file_input((amass_folder() / "CMU/02/no_poses.npz").string())},
                          testing::humanoid_skeleton(), ImportOptions{}, 1);
  EXPECT_TRUE(failed.set.clips.empty());
  EXPECT_FALSE(failed.ignored_body_shape);
}

TEST(MotionFolderImport, DuplicateNamesAreSkippedUnread) {
  const std::string walk = (amass_folder() / "ACCAD/Male1/Walk_poses.npz").string();
  const std::string other = (amass_folder() / "CMU/01/01_01_poses.npz").string();
  const MotionImportResult result =
      import_motion_files({{walk, "clip"}, {other, "clip"}, {"/nonexistent/x.npz", "x"}},
                          testing::humanoid_skeleton(), ImportOptions{}, 2);
  ASSERT_EQ(result.set.clips.size(), 1u);
  EXPECT_EQ(result.set.clips[0].source, walk);
  ASSERT_EQ(result.skipped.size(), 2u);
  EXPECT_EQ(result.skipped[0].path, other);
  EXPECT_EQ(result.skipped[0].reason, "clip name 'clip' is already taken by " + walk);
  EXPECT_EQ(result.skipped[1].path, "/nonexistent/x.npz");
}

TEST(MotionFolderImport, FindsBvhFilesToo) {
  const fs::path dir =
      fs::path(mpyr::testing::temp_path("mpyr_motion_folder_import_test", "mixed"));
  fs::remove_all(dir);
  fs::create_directories(dir / "cmu");
  fs::copy_file(testing::bundled_clip_path("13_32"), dir / "cmu/13_32.BVH");
  fs::copy_file(amass_folder() / "CMU/01/01_01_poses.npz", dir / "a.npz");
  const MotionImportResult result =
      import_motion_folder(dir.string(), testing::humanoid_skeleton(), ImportOptions{}, 2);
  ASSERT_EQ(result.set.clips.size(), 2u);
  EXPECT_TRUE(result.skipped.empty());
  EXPECT_EQ(result.set.clips[0].name, "a");
  EXPECT_EQ(result.set.clips[1].name, "cmu/13_32");
  EXPECT_GT(result.set.clips[1].frame_count, 80);  // 2.8 s at 30 Hz
  EXPECT_FALSE(result.ignored_body_shape);
}

TEST(MotionFolderImport, SkippedTsvKeepsOneLinePerFile) {
  EXPECT_EQ(skipped_files_tsv({{"a/b.npz", "a/b.npz: bad\tthing\nhere"}, {"c.bvh", "why"}}),
            "a/b.npz\ta/b.npz: bad thing here\nc.bvh\twhy\n");
  EXPECT_EQ(skipped_files_tsv({}), "");
}

}  // namespace
}  // namespace mpyr::humanoid
