// Clip lists by name (humanoid/clip_selection.hpp): the bundled held-out split resolves to four
// clips of the bundled set; unknown and repeated names are refused with the file and line; the
// command-line form (repeats allowed on request) and the complement.
#include "humanoid/clip_selection.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "humanoid/motion_file_error.hpp"
#include "humanoid/motion_set_file.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

const MotionLibrary& bundled() {
  static const MotionLibrary library(load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"),
                                     testing::humanoid_model());
  return library;
}

std::string write_list(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("mpyr_clip_selection_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ClipSelection, TheBundledSplitHoldsOutFourClips) {
  const std::vector<int> held_out = read_clip_list(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.heldout", bundled());
  ASSERT_EQ(held_out.size(), 4u);
  std::vector<std::string> names;
  for (const int c : held_out) names.push_back(bundled().clip(c).name);
  EXPECT_EQ(names, (std::vector<std::string>{"132_19", "16_35", "16_53", "16_33"}));
  for (const int c : held_out) EXPECT_GE(c, 10) << "the first ten clips stay in training";
  EXPECT_EQ(complement_clips(held_out, bundled().clip_count()).size(), 13u);
}

TEST(ClipSelection, UnknownAndRepeatedNamesAreRefusedWithTheirLine) {
  const std::string unknown = write_list("unknown.txt", "# a comment\n07_01\n\n99_99  # not bundled\n");
  try {
    read_clip_list(unknown, bundled());
    FAIL() << "an unknown clip was accepted";
  } catch (const MotionFileError& error) {
    EXPECT_EQ(error.line(), 4);
    EXPECT_NE(std::string(error.what()).find("no clip '99_99'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("07_01"), std::string::npos) << "lists the clips the set has";
  }
  const std::string twice = write_list("twice.txt", "07_01\n10_06\n07_01\n");
  try {
    read_clip_list(twice, bundled());
    FAIL() << "a repeated clip was accepted";
  } catch (const MotionFileError& error) {
    EXPECT_EQ(error.line(), 3);
  }
  EXPECT_THROW(read_clip_list(write_list("no_such_file.txt", "").append(".missing"), bundled()), MotionFileError);
}

TEST(ClipSelection, CommandLineListsResolveInTheirOrder) {
  EXPECT_EQ(parse_clip_list("10_06, 07_01", bundled(), "--clips"), (std::vector<int>{1, 0}));
  EXPECT_THROW(parse_clip_list("07_01,,10_06", bundled(), "--clips"), std::invalid_argument);
  EXPECT_THROW(parse_clip_list("nope", bundled(), "--clips"), std::invalid_argument);
  EXPECT_THROW(parse_clip_list("07_01,07_01", bundled(), "--clips"), std::invalid_argument);
  EXPECT_EQ(parse_clip_list("07_01,10_06,07_01", bundled(), "--clips", true),
            (std::vector<int>{0, 1, 0}));  // a sequence may repeat a clip
  EXPECT_EQ(complement_clips({0, 2}, 4), (std::vector<int>{1, 3}));
}

}  // namespace
}  // namespace mpyr::humanoid
