// BVH reader: structure of small hand-written files, forward kinematics worked out by hand, and
// error messages that name the file, the line and what was expected.
#include <gtest/gtest.h>

#include <string>

#include "humanoid/bvh.hpp"
#include "humanoid/bvh_kinematics.hpp"
#include "tests/humanoid/bvh_samples.hpp"

namespace mpyr::humanoid {
namespace {

using test::kChainBvh;
using test::kOddOrderBvh;
using test::with_line;

void expect_near(const Vec3& actual, const Vec3& expected, const char* what) {
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(actual[a], expected[a], 1e-12) << what << " axis " << a;
}

TEST(BvhReader, ChainStructure) {
  const BvhMotion m = parse_bvh(kChainBvh, "<chain>");
  ASSERT_EQ(m.skeleton.joints.size(), 3u);
  EXPECT_EQ(m.skeleton.joints[0].name, "A");
  EXPECT_EQ(m.skeleton.joints[2].name, "C");
  EXPECT_EQ(m.skeleton.joints[0].parent, -1);
  EXPECT_EQ(m.skeleton.joints[1].parent, 0);
  EXPECT_EQ(m.skeleton.joints[2].parent, 1);
  EXPECT_EQ(m.skeleton.channel_count, 12);
  EXPECT_EQ(m.skeleton.joints[1].channel_start, 6);
  EXPECT_EQ(m.skeleton.joints[2].channel_start, 9);
  EXPECT_EQ(m.skeleton.joints[0].channels[3], BvhChannel::Zrotation);
  ASSERT_EQ(m.skeleton.end_sites.size(), 1u);
  EXPECT_EQ(m.skeleton.end_sites[0].joint, 2);
  EXPECT_DOUBLE_EQ(m.skeleton.end_sites[0].offset[2], 3.0);
  EXPECT_EQ(m.frame_count, 2);
  EXPECT_DOUBLE_EQ(m.frame_time, 0.5);
  ASSERT_EQ(m.values.size(), 24u);
  EXPECT_DOUBLE_EQ(m.frame(1)[3], 90.0);
  EXPECT_EQ(m.skeleton.find_joint("B"), 1);
  EXPECT_EQ(m.skeleton.find_joint("Z"), -1);
}

TEST(BvhReader, ChainForwardKinematicsByHand) {
  const BvhMotion m = parse_bvh(kChainBvh, "<chain>");
  const BvhGlobalPose rest = bvh_forward_kinematics(m.skeleton, m.frame(0));
  expect_near(rest.joint_position[1], {0, 2, 0}, "B rest");
  expect_near(rest.joint_position[2], {1, 2, 0}, "C rest");
  expect_near(rest.end_site_position[0], {1, 2, 3}, "tip rest");
  // Frame 1: root at (1, 2, 3) turned 90 deg about z; B turned 90 deg about its x.
  // B = root + Rz90 (0,2,0) = (-1,2,3); C = B + Rz90 Rx90 (1,0,0) = B + (0,1,0);
  // tip = C + Rz90 Rx90 (0,0,3) = C + Rz90 (0,-3,0) = C + (3,0,0).
  const BvhGlobalPose pose = bvh_forward_kinematics(m.skeleton, m.frame(1));
  expect_near(pose.joint_position[0], {1, 2, 3}, "A");
  expect_near(pose.joint_position[1], {-1, 2, 3}, "B");
  expect_near(pose.joint_position[2], {-1, 3, 3}, "C");
  expect_near(pose.end_site_position[0], {2, 3, 3}, "tip");
}

TEST(BvhReader, NonStandardChannelOrderByHand) {
  const BvhMotion m = parse_bvh(kOddOrderBvh, "<odd>");
  ASSERT_EQ(m.skeleton.joints.size(), 2u);
  EXPECT_EQ(m.skeleton.joints[0].name, "R");
  EXPECT_EQ(m.skeleton.channel_count, 7);
  EXPECT_EQ(m.skeleton.joints[1].channel_start, 5);
  EXPECT_DOUBLE_EQ(m.frame_time, 0.0333333);
  // Root translation: Xposition 7, Zposition 5, no Yposition so OFFSET y = 20 stays.
  // Root rotation = Rx90 Rz90 Ry0 (channel order): T = root + Rx90 Rz90 (1,0,0) = root + (0,0,1).
  const BvhGlobalPose pose = bvh_forward_kinematics(m.skeleton, m.frame(0));
  expect_near(pose.joint_position[0], {7, 20, 5}, "R");
  expect_near(pose.joint_position[1], {7, 20, 6}, "T");
  expect_near(quat_rotate(pose.joint_rotation[0], {0, 0, 1}), {0, -1, 0}, "R applied to z");
  // tip = T + Rx90 Rz90 (0,1,0) = T + Rx90 (-1,0,0) = T + (-1,0,0).
  expect_near(pose.end_site_position[0], {6, 20, 6}, "tip frame 0");
  // Frame 1: T rotates Ry90 then Rx90: Rx90 (0,1,0) = (0,0,1), Ry90 (0,0,1) = (1,0,0), root maps
  // (1,0,0) to (0,0,1). The other order (Rx90 Ry90) would give (7,19,6).
  const BvhGlobalPose turned = bvh_forward_kinematics(m.skeleton, m.frame(1));
  expect_near(turned.end_site_position[0], {7, 20, 7}, "tip frame 1");
}

TEST(BvhReader, AcceptsSeveralRootsAndZeroFrames) {
  const std::string text =
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Yrotation\n}\nROOT b\n{\nOFFSET 1 1 1\n"
      "CHANNELS 0\nEnd Site\n{\nOFFSET 0 0 1\n}\n}\nMOTION\nFrames: 0\nFrame Time: 1\n";
  const BvhMotion m = parse_bvh(text, "<roots>");
  ASSERT_EQ(m.skeleton.joints.size(), 2u);
  EXPECT_EQ(m.skeleton.joints[1].parent, -1);
  EXPECT_EQ(m.skeleton.channel_count, 1);
  EXPECT_EQ(m.frame_count, 0);
  EXPECT_TRUE(m.values.empty());
}

TEST(BvhReader, JointNamesMayHoldSpaces) {
  const BvhMotion m = parse_bvh(with_line(kChainBvh, 6, "  JOINT Left Up Leg"), "<names>");
  EXPECT_EQ(m.skeleton.joints[1].name, "Left Up Leg");
}

// Parses `text`, expects a MotionFileError whose message starts with "<file>:<line>:" and holds
// every fragment.
void expect_error(const std::string& text, long line, const std::vector<std::string>& fragments) {
  try {
    parse_bvh(text, "clip.bvh");
    ADD_FAILURE() << "no error; expected one at line " << line;
  } catch (const MotionFileError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.file(), "clip.bvh");
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_EQ(message.rfind("clip.bvh:" + std::to_string(line) + ": ", 0), 0u) << message;
    for (const std::string& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(BvhReaderErrors, HeaderAndStructure) {
  expect_error("", 1, {"expected HIERARCHY", "found end of file"});
  expect_error(with_line(kChainBvh, 1, "HIERARCHIE"), 1, {"expected HIERARCHY", "'HIERARCHIE'"});
  expect_error(with_line(kChainBvh, 4, "  CHANNELS 0"), 4, {"expected OFFSET", "joint 'A'", "'CHANNELS'"});
  expect_error(with_line(kChainBvh, 10, "    JOINT B"), 10, {"unique joint name", "'B'", "first at line 6"});
  expect_error(with_line(kChainBvh, 16, ""), 16, {"expected OFFSET in the End Site of joint 'C'", "found '}'"});
  expect_error(with_line(kChainBvh, 14, "      Finish Site"), 14, {"JOINT, End Site or '}'", "'Finish'"});
  expect_error(with_line(kChainBvh, 6, "  JOINT"), 6, {"joint name after JOINT"});
  expect_error(with_line(kChainBvh, 6, "  JOINT x\x01y"), 6, {"control characters", "\\x01"});
}

TEST(BvhReaderErrors, UnbalancedBraces) {
  // Without B's '}' (line 19), A's '}' closes B and MOTION (now line 20) arrives inside A.
  expect_error(with_line(kChainBvh, 19, ""), 20, {"JOINT, End Site or '}' closing joint 'A' (opened at line 2)", "'MOTION'"});
  expect_error(with_line(kChainBvh, 20, "}\n}"), 21, {"expected ROOT or MOTION", "found '}'"});
  expect_error(with_line(kChainBvh, 11, ""), 11, {"'{' opening joint 'C'", "'OFFSET'"});
}

TEST(BvhReaderErrors, ChannelsAndNumbers) {
  expect_error(with_line(kChainBvh, 9, "CHANNELS 7 Zrotation"), 9, {"CHANNELS count of joint 'B' <= 6", "'7'"});
  expect_error(with_line(kChainBvh, 9, "CHANNELS 3 Zrotation Wrotation Xrotation"), 9,
               {"channel 2 of 3 of joint 'B'", "'Wrotation'"});
  expect_error(with_line(kChainBvh, 9, "CHANNELS 3 Zrotation Zrotation Xrotation"), 9, {"each channel at most once"});
  expect_error(with_line(kChainBvh, 9, "CHANNELS -1"), 9, {">= 0", "'-1'"});
  expect_error(with_line(kChainBvh, 8, "OFFSET 0 two 0"), 8, {"expected a number (y of the OFFSET of joint 'B')", "'two'"});
  expect_error(with_line(kChainBvh, 8, "OFFSET 0 nan 0"), 8, {"finite number", "'nan'"});
  expect_error(with_line(kChainBvh, 8, "OFFSET 0 1e999 0"), 8, {"finite number"});
  expect_error(with_line(kChainBvh, 8, "OFFSET 0 1e9 0"), 8, {"magnitude <= 10000000"});
}

TEST(BvhReaderErrors, MotionSection) {
  expect_error(with_line(kChainBvh, 22, "Frames: -2"), 22, {"frame count >= 0", "'-2'"});
  expect_error(with_line(kChainBvh, 22, "Frames: 2.5"), 22, {"an integer frame count", "'2.5'"});
  expect_error(with_line(kChainBvh, 22, "Frames: 999999999999"), 22, {"frame count <= 10000000"});
  expect_error(with_line(kChainBvh, 22, "Frame: 2"), 22, {"'Frames:' after MOTION"});
  expect_error(with_line(kChainBvh, 23, "Frame Time: 0"), 23, {"Frame Time > 0"});
  expect_error(with_line(kChainBvh, 23, "Frame Time: inf"), 23, {"finite number"});
  expect_error(with_line(kChainBvh, 23, "Frame Time: 0.5 extra"), 23, {"end of line after the Frame Time", "'extra'"});
  expect_error(with_line(kChainBvh, 25, "1 2 3 90 0 0 0 0 90 0 0"), 25, {"expected 12 values in frame 1, found 11"});
  expect_error(with_line(kChainBvh, 25, "1 2 3 90 0 0 0 0 90 0 0 0 7"), 25, {"12 values in frame 1", "(no more)", "'7'"});
  expect_error(with_line(kChainBvh, 24, "0 0 0 0 0 0 0 0 0 x 0 0"), 24, {"channel value of frame 0", "'x'"});
  expect_error(with_line(kChainBvh, 24, "0 0 0 0 0 0 0 0 0 -nan 0 0"), 24, {"finite number", "'-nan'"});
  expect_error(std::string(kChainBvh) + "5 5 5\n", 26, {"end of file after 2 frames (Frames: at line 22)", "'5'"});
  expect_error(with_line(kChainBvh, 21, ""), 21, {"ROOT or MOTION", "'Frames:'"});
}

TEST(BvhReaderErrors, TruncatedFilesName) {
  // Cut in the middle of line 8 ("    OFFSET 0 2"): the third number is missing.
  const std::string text = kChainBvh;
  expect_error(text.substr(0, text.find("2 0\n    CHANNELS") + 1), 8, {"z of the OFFSET of joint 'B'", "found end of file"});
  // Frames says 2 but only one data line is there.
  expect_error(with_line(kChainBvh, 25, ""), 24, {"expected 2 frames (Frames: at line 22), found 1"});
}

TEST(BvhReaderErrors, HugeDeclaredFrameCountDoesNotAllocate) {
  // 5e6 frames x 12 channels would be 480 MB; the two data lines present are all that is read.
  expect_error(with_line(kChainBvh, 22, "Frames: 5000000"), 25, {"expected 5000000 frames", "found 2"});
  // Over the value cap (frames x channels) is refused before reading any frame.
  BvhLimits limits;
  limits.max_values = 20;
  try {
    parse_bvh(kChainBvh, "clip.bvh", limits);
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    EXPECT_EQ(error.line(), 22);
    EXPECT_NE(std::string(error.what()).find("at most 20 values"), std::string::npos) << error.what();
  }
}

TEST(BvhReaderErrors, DepthIsCapped) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
  for (int i = 1; i < 300; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < 300; ++i) text += "}\n";
  text += "MOTION\nFrames: 0\nFrame Time: 1\n";
  // Joint j256 is the 257th level; its JOINT keyword is on line 2 + 3 * 256.
  expect_error(text, 2 + 3 * 256, {"at most 256 joints deep"});
}

TEST(BvhReaderErrors, MissingFileNamesThePath) {
  try {
    load_bvh("/nonexistent/dir/clip.bvh");
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    EXPECT_EQ(error.file(), "/nonexistent/dir/clip.bvh");
    EXPECT_NE(std::string(error.what()).find("expected a readable file"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace mpyr::humanoid
