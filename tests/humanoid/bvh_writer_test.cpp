// BVH writer: exact text of a small file, and write-then-read round trips compared as rotations
// (geodesic angle <= 1e-4 rad), also after re-expressing every joint in another Euler order.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "humanoid/bvh.hpp"
#include "humanoid/bvh_kinematics.hpp"
#include "humanoid/bvh_writer.hpp"
#include "tests/humanoid/bvh_samples.hpp"

namespace mpyr::humanoid {
namespace {

TEST(BvhWriter, WritesTheExpectedText) {
  const BvhMotion m = parse_bvh(test::kOddOrderBvh, "<odd>");
  BvhWriteOptions options;
  options.decimals = 2;
  const std::string expected =
      "HIERARCHY\n"
      "ROOT R\n"
      "{\n"
      "\tOFFSET 10.00 20.00 30.00\n"
      "\tCHANNELS 5 Xrotation Zposition Zrotation Xposition Yrotation\n"
      "\tJOINT T\n"
      "\t{\n"
      "\t\tOFFSET 1.00 0.00 0.00\n"
      "\t\tCHANNELS 2 Yrotation Xrotation\n"
      "\t\tEnd Site\n"
      "\t\t{\n"
      "\t\t\tOFFSET 0.00 1.00 0.00\n"
      "\t\t}\n"
      "\t}\n"
      "}\n"
      "MOTION\n"
      "Frames: 2\n"
      "Frame Time: 0.0333333\n"
      "90.00 5.00 90.00 7.00 0.00 0.00 0.00\n"
      "90.00 5.00 90.00 7.00 0.00 90.00 90.00\n";
  EXPECT_EQ(write_bvh(m, options), expected);
}

// Largest geodesic angle between the local joint rotations of two motions over all frames.
double max_rotation_error(const BvhMotion& a, const BvhMotion& b) {
  double worst = 0.0;
  for (int f = 0; f < a.frame_count; ++f)
    for (std::size_t j = 0; j < a.skeleton.joints.size(); ++j)
      worst = std::max(worst, quat_angle_between(bvh_local_rotation(a.skeleton.joints[j], a.frame(f)),
                                                 bvh_local_rotation(b.skeleton.joints[j], b.frame(f))));
  return worst;
}

TEST(BvhWriter, CmuClipRoundTripInAnotherEulerOrder) {
  const BvhMotion original = load_bvh(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/115_02.bvh");
  // 115_02's root sits near the ZYX gimbal pole (README), the hard case for re-expression.
  const BvhMotion xyz = bvh_with_rotation_order(original, {0, 1, 2});
  EXPECT_EQ(xyz.skeleton.joints[0].channels[3], BvhChannel::Xrotation);
  EXPECT_EQ(xyz.skeleton.joints[0].channels[0], BvhChannel::Xposition);
  const BvhMotion reread = parse_bvh(write_bvh(xyz), "<written>");
  ASSERT_EQ(reread.frame_count, original.frame_count);
  ASSERT_EQ(reread.skeleton.joints.size(), original.skeleton.joints.size());
  EXPECT_LE(max_rotation_error(original, reread), 1e-4);
  // The Euler numbers themselves changed, so the check above compares rotations, not copies.
  double largest_change = 0.0;
  for (std::size_t i = 0; i < original.values.size(); ++i)
    largest_change = std::max(largest_change, std::fabs(original.values[i] - reread.values[i]));
  EXPECT_GT(largest_change, 10.0);
  for (int f = 0; f < original.frame_count; f += 50) {
    const BvhGlobalPose p = bvh_forward_kinematics(original.skeleton, original.frame(f));
    const BvhGlobalPose q = bvh_forward_kinematics(reread.skeleton, reread.frame(f));
    for (std::size_t s = 0; s < p.end_site_position.size(); ++s)
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(p.end_site_position[s][a], q.end_site_position[s][a], 1e-3);
  }
}

TEST(BvhWriter, RandomRotationsSurviveWriteAndRead) {
  // A 5-joint skeleton with a different Euler order per joint, posed from known quaternions.
  const EulerAxes orders[5] = {{2, 1, 0}, {0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}};
  BvhMotion m;
  m.source = "<random>";
  for (int j = 0; j < 5; ++j) {
    BvhJoint joint;
    joint.name = "joint " + std::to_string(j);
    joint.parent = j - 1;
    joint.offset = {0.1 * j, 1.0, -0.2};
    joint.channel_start = m.skeleton.channel_count;
    if (j == 0) joint.channels = {BvhChannel::Zposition, BvhChannel::Xposition, BvhChannel::Yposition};
    for (const int axis : orders[j]) joint.channels.push_back(static_cast<BvhChannel>(3 + axis));
    m.skeleton.channel_count += static_cast<int>(joint.channels.size());
    m.skeleton.joints.push_back(joint);
  }
  m.skeleton.end_sites.push_back({4, {0, 0.5, 0}});
  m.frame_time = 1.0 / 120;
  m.frame_count = 200;
  m.values.assign(static_cast<std::size_t>(m.frame_count * m.skeleton.channel_count), 0.0);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  std::vector<Quat> truth;
  for (int f = 0; f < m.frame_count; ++f) {
    m.frame(f)[0] = gauss(rng);
    for (int j = 0; j < 5; ++j) {
      const Quat q = quat_normalized({gauss(rng), gauss(rng), gauss(rng), gauss(rng)});
      truth.push_back(q);
      set_bvh_local_rotation(m.skeleton.joints[j], q, m.frame(f));
    }
  }
  const BvhMotion reread = parse_bvh(write_bvh(m), "<written>");
  EXPECT_EQ(reread.skeleton.joints[3].name, "joint 3");
  double worst = 0.0;
  for (int f = 0; f < m.frame_count; ++f)
    for (int j = 0; j < 5; ++j)
      worst = std::max(worst, quat_angle_between(truth[static_cast<std::size_t>(f * 5 + j)],
                                                 bvh_local_rotation(reread.skeleton.joints[j], reread.frame(f))));
  EXPECT_LE(worst, 1e-4);
  EXPECT_NEAR(reread.frame(7)[0], m.frame(7)[0], 1e-6);
}

TEST(BvhWriter, RefusesInconsistentMotions) {
  BvhMotion m = parse_bvh(test::kChainBvh, "<chain>");
  BvhMotion bad = m;
  bad.values.pop_back();
  EXPECT_THROW(write_bvh(bad), std::invalid_argument);
  bad = m;
  bad.skeleton.joints[2].parent = 2;
  EXPECT_THROW(write_bvh(bad), std::invalid_argument);
  bad = m;
  bad.skeleton.joints[1].name = "A";
  EXPECT_THROW(write_bvh(bad), std::invalid_argument);
  bad = m;
  bad.skeleton.joints[1].channel_start = 5;
  EXPECT_THROW(write_bvh(bad), std::invalid_argument);
  bad = m;
  bad.values[3] = std::nan("");
  EXPECT_THROW(write_bvh(bad), std::invalid_argument);
  bad = m;
  bad.skeleton.joints[0].name = "new\nline";
  EXPECT_THROW(write_bvh(bad), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::humanoid
