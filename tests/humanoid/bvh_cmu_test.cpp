// Every bundled CMU clip (data/motions/cmu) parses with the figures its README states, and its
// forward kinematics look like a person standing on a Y-up floor in CMU units.
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>

#include "humanoid/bvh.hpp"
#include "humanoid/bvh_kinematics.hpp"

namespace mpyr::humanoid {
namespace {

struct ClipFacts {
  const char* file;
  int frames;
  double frame_time;
  bool has_units_row;  // README "Units" table measured this clip (with an independent checker)
  double lowest_toe_y, hips_y_min, hips_y_max;
};

// Frames and Frame Time from data/motions/cmu/README.md and README-30fps.md; toe and hip heights
// from the README's "Units" table (frames 1.., two decimals). 80_10 and 83_66 are not in it.
constexpr ClipFacts kClips[] = {
    {"07_01", 317, 0.0083333, true, -0.10, 15.75, 17.51},  {"35_17", 168, 0.0083333, true, 0.05, 16.71, 18.65},
    {"16_07", 423, 0.0083333, true, -0.06, 15.00, 25.36},  {"16_27", 244, 0.0083333, true, 0.17, 16.28, 17.59},
    {"115_02", 401, 0.0083333, true, 0.99, 17.32, 18.22},  {"13_32", 85, 0.0333333, true, 0.49, 15.16, 23.77},
    {"115_06", 90, 0.0333333, true, 0.39, 10.68, 18.15},   {"10_06", 144, 0.0333333, true, -0.15, 14.14, 18.25},
    {"80_10", 194, 0.0333333, false, 0, 0, 0},            {"83_66", 169, 0.0333333, false, 0, 0, 0},
};

void PrintTo(const ClipFacts& facts, std::ostream* out) { *out << facts.file; }

std::string clip_path(const char* name) { return std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/" + name + ".bvh"; }

class CmuClip : public ::testing::TestWithParam<ClipFacts> {};

TEST_P(CmuClip, ParsesWithReadmeFigures) {
  const ClipFacts facts = GetParam();
  const BvhMotion m = load_bvh(clip_path(facts.file));
  EXPECT_EQ(m.skeleton.joints.size(), 31u);
  EXPECT_EQ(m.skeleton.end_sites.size(), 7u);
  EXPECT_EQ(m.skeleton.channel_count, 96);
  EXPECT_EQ(m.frame_count, facts.frames);
  EXPECT_DOUBLE_EQ(m.frame_time, facts.frame_time);
  ASSERT_EQ(m.values.size(), static_cast<std::size_t>(facts.frames) * 96);
  const BvhJoint& hips = m.skeleton.joints[0];
  EXPECT_EQ(hips.name, "Hips");
  ASSERT_EQ(hips.channels.size(), 6u);
  EXPECT_EQ(hips.channels[3], BvhChannel::Zrotation);
  EXPECT_EQ(hips.channels[5], BvhChannel::Xrotation);
  EXPECT_EQ(m.skeleton.joints[30].name, "RThumb");
  EXPECT_EQ(m.skeleton.joints[m.skeleton.find_joint("LeftFoot")].parent, m.skeleton.find_joint("LeftLeg"));
}

TEST_P(CmuClip, ForwardKinematicsMatchReadme) {
  const ClipFacts facts = GetParam();
  const BvhMotion m = load_bvh(clip_path(facts.file));
  const int left_toe = m.skeleton.find_joint("LeftToeBase"), right_toe = m.skeleton.find_joint("RightToeBase");
  const int head = m.skeleton.find_joint("Head");
  double lowest_toe = 1e9, hips_min = 1e9, hips_max = -1e9;
  for (int f = 1; f < m.frame_count; ++f) {  // frame 0 is the rest pose (README)
    const BvhGlobalPose pose = bvh_forward_kinematics(m.skeleton, m.frame(f));
    hips_min = std::min(hips_min, pose.joint_position[0][1]);
    hips_max = std::max(hips_max, pose.joint_position[0][1]);
    for (std::size_t s = 0; s < m.skeleton.end_sites.size(); ++s) {
      const int joint = m.skeleton.end_sites[s].joint;
      if (joint == left_toe || joint == right_toe) lowest_toe = std::min(lowest_toe, pose.end_site_position[s][1]);
      if (joint == head && f == 1) {
        EXPECT_GT(pose.end_site_position[s][1], pose.joint_position[0][1] + 5.0);
      }
    }
  }
  if (facts.has_units_row) {
    EXPECT_NEAR(lowest_toe, facts.lowest_toe_y, 0.006);
    EXPECT_NEAR(hips_min, facts.hips_y_min, 0.006);
    EXPECT_NEAR(hips_max, facts.hips_y_max, 0.006);
  } else {
    // Standing height in CMU units; 83_66's floor sits about 3 units up (see docs/motion-data.md).
    EXPECT_GT(lowest_toe, -1.5);
    EXPECT_LT(lowest_toe, 4.0);
    EXPECT_GT(hips_min, 14.0);
    EXPECT_LT(hips_max, 20.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, CmuClip, ::testing::ValuesIn(kClips),
                         [](const auto& info) { return std::string("clip_") + info.param.file; });

}  // namespace
}  // namespace mpyr::humanoid
