// Retargeting onto the SMPL humanoid: the skeleton read from assets/smpl_humanoid.xml, exact
// reproduction of a source that is the humanoid itself (in two axis conventions), rest-pose
// alignment of a splayed leg, bone directions of every bundled CMU clip, and the config file.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "humanoid/bvh_kinematics.hpp"
#include "humanoid/retarget.hpp"

namespace mpyr::humanoid {
namespace {

const SmplSkeleton& humanoid() {
  static const SmplSkeleton skeleton =
      smpl_skeleton_from_model(engine::load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"));
  return skeleton;
}

constexpr double kDeg = std::numbers::pi / 180.0;
const Quat kRx90 = {std::sqrt(0.5), std::sqrt(0.5), 0, 0};

double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 c = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  return std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

TEST(SmplSkeleton, ReadFromTheBundledAsset) {
  const SmplSkeleton& s = humanoid();
  // Numbers from assets/smpl_humanoid.xml.
  EXPECT_DOUBLE_EQ(s.offset[2][1], -0.3752);  // L_Knee pos y
  EXPECT_DOUBLE_EQ(s.offset[0][2], 0.9367);   // Pelvis pos z
  EXPECT_NEAR(s.rest_quat[0][1], std::sqrt(0.5), 1e-12);
  EXPECT_EQ(s.foot_shapes.size(), 4u);
  const std::vector<Quat> rest(kSmplJointCount - 1, quat_identity());
  const SmplPose pose = smpl_forward_kinematics(s, s.offset[0], s.rest_quat[0], rest);
  // L_Toe: sum of offsets (0.1166, -0.9204, 0.0643) turned by Rx90 to (x, -z, y), plus the pelvis.
  EXPECT_NEAR(pose.position[4][0], 0.1166, 1e-12);
  EXPECT_NEAR(pose.position[4][1], -0.0643, 1e-12);
  EXPECT_NEAR(pose.position[4][2], 0.9367 - 0.9204, 1e-12);
  // The asset's comment: at rest the bottom of the R_Ankle box is on the floor (MuJoCo 2.2.2).
  EXPECT_NEAR(lowest_foot_height(s, pose), 0.0, 1e-4);
}

// A BVH skeleton that is the humanoid itself: SMPL names, SMPL offsets in centimetres, expressed
// in `basis` (native SMPL axes turned by it).
BvhMotion humanoid_as_bvh(const Quat& basis, int frames) {
  BvhMotion m;
  m.source = "<humanoid.bvh>";
  for (int j = 0; j < kSmplJointCount; ++j) {
    BvhJoint joint;
    joint.name = kSmplJointNames[static_cast<std::size_t>(j)];
    joint.parent = kSmplParents[static_cast<std::size_t>(j)];
    const Vec3 offset = j == 0 ? Vec3{0, 0, 0} : quat_rotate(basis, humanoid().offset[static_cast<std::size_t>(j)]);
    joint.offset = {100 * offset[0], 100 * offset[1], 100 * offset[2]};
    joint.channel_start = m.skeleton.channel_count;
    if (j == 0) joint.channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition};
    for (const BvhChannel c : {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}) joint.channels.push_back(c);
    m.skeleton.channel_count += static_cast<int>(joint.channels.size());
    m.skeleton.joints.push_back(joint);
  }
  m.frame_time = 1.0 / 30;
  m.frame_count = frames;
  m.values.assign(static_cast<std::size_t>(frames * m.skeleton.channel_count), 0.0);
  return m;
}

RetargetConfig identity_config() {
  RetargetConfig config;
  for (std::size_t j = 0; j < kSmplJointCount; ++j) config.source_joint[j] = kSmplJointNames[j];
  config.unit_scale = 0.01;
  config.root_scale = 1.0;
  config.recentre = false;
  config.match_feet = false;
  config.ground = Grounding::Off;
  return config;
}

TEST(Retarget, HumanoidSourceRestAndKnownRotations) {
  BvhMotion m = humanoid_as_bvh(quat_identity(), 2);
  m.frame(0)[1] = 93.67;  // root height, cm, Y up
  m.frame(1)[1] = 93.67;
  m.frame(1)[4] = 90;                  // root Yrotation (channels: X Y Z pos, Z Y X rot)
  m.frame(1)[6 + 3 * 1 + 2] = 90;      // L_Knee (joint 2 starts at 6 + 3) Xrotation
  const RetargetedMotion r = retarget_bvh(m, humanoid(), identity_config());
  ASSERT_EQ(r.frame_count, 2);
  for (const Quat& a : r.rest_alignment) EXPECT_LE(quat_angle_between(a, quat_identity()), 1e-9);
  // Frame 0: every joint at rest, the Pelvis at its rest pose in the world.
  EXPECT_NEAR(r.root_position[0][2], 0.9367, 1e-12);
  EXPECT_LE(quat_angle_between(r.root_rotation[0], kRx90), 1e-12);
  for (const Quat& q : r.joints(0)) EXPECT_LE(quat_angle_between(q, quat_identity()), 1e-12);
  // Frame 1: the knee's local rotation is Rx90 exactly; the source's turn about its up axis (y)
  // is a turn about world z: root = Rz90 Rx90.
  EXPECT_LE(quat_angle_between(r.joints(1)[1], quat_from_axis_rotation(0, 90 * kDeg)), 1e-12);
  EXPECT_LE(quat_angle_between(r.joints(1)[0], quat_identity()), 1e-12);
  EXPECT_LE(quat_angle_between(r.root_rotation[1], quat_multiply(quat_from_axis_rotation(2, 90 * kDeg), kRx90)), 1e-12);
}

// With the humanoid as its own source, retargeting reproduces every joint position exactly.
void expect_positions_reproduced(const Quat& basis, const Vec3& up, const Vec3& forward) {
  BvhMotion m = humanoid_as_bvh(basis, 20);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-60, 60), position(-100, 100);
  for (int f = 0; f < m.frame_count; ++f) {
    for (int c = 0; c < 3; ++c) m.frame(f)[static_cast<std::size_t>(c)] = position(rng);
    for (int c = 3; c < m.skeleton.channel_count; ++c) m.frame(f)[static_cast<std::size_t>(c)] = angle(rng);
  }
  RetargetConfig config = identity_config();
  config.up = up;
  config.forward = forward;
  const RetargetedMotion r = retarget_bvh(m, humanoid(), config);
  // World = Pelvis rest frame (Rx90) after undoing `basis`.
  const Quat to_world = quat_multiply(kRx90, quat_conjugate(basis));
  double worst = 0.0;
  for (int f = 0; f < m.frame_count; ++f) {
    const BvhGlobalPose source = bvh_forward_kinematics(m.skeleton, m.frame(f));
    const SmplPose pose = r.pose(humanoid(), f);
    for (std::size_t j = 0; j < kSmplJointCount; ++j) {
      const Vec3 expected = quat_rotate(to_world, source.joint_position[j]);
      for (int a = 0; a < 3; ++a) worst = std::max(worst, std::fabs(pose.position[j][a] - 0.01 * expected[a]));
    }
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(Retarget, HumanoidSourceReproducesPositionsYUp) { expect_positions_reproduced(quat_identity(), {0, 1, 0}, {0, 0, 1}); }

TEST(Retarget, HumanoidSourceReproducesPositionsZUp) {
  // The same figure written Z up, facing -y: native axes turned by Rx90 (y -> z, z -> -y).
  expect_positions_reproduced(kRx90, {0, 0, 1}, {0, -1, 0});
}

TEST(Retarget, RestAlignmentFollowsASplayedSourceLeg) {
  // The source's left thigh points 20 degrees outward (about z) at rest, as CMU legs do.
  BvhMotion m = humanoid_as_bvh(quat_identity(), 1);
  const Quat splay = quat_from_axis_rotation(2, 20 * kDeg);
  m.skeleton.joints[2].offset = quat_rotate(splay, m.skeleton.joints[2].offset);
  const RetargetedMotion r = retarget_bvh(m, humanoid(), identity_config());
  const SmplPose pose = r.pose(humanoid(), 0);
  // Thigh: along the splayed source thigh (in world axes); shin: along the unchanged source shin.
  const Vec3 thigh = sub(pose.position[2], pose.position[1]), shin = sub(pose.position[3], pose.position[2]);
  EXPECT_LE(angle_between(thigh, quat_rotate(kRx90, quat_rotate(splay, humanoid().offset[2]))), 1e-9);
  EXPECT_LE(angle_between(shin, quat_rotate(kRx90, humanoid().offset[3])), 1e-9);
  // The alignment is the smallest turn between the two thighs (a little under 20 degrees, since the
  // thigh is not perpendicular to the splay axis).
  const Vec3 thigh_rest = humanoid().offset[2];
  EXPECT_NEAR(quat_angle_between(r.rest_alignment[1], quat_identity()),
              angle_between(thigh_rest, quat_rotate(splay, thigh_rest)), 1e-9);
  // Bone lengths stay the humanoid's.
  EXPECT_NEAR(std::hypot(thigh[0], thigh[1], thigh[2]),
              std::hypot(humanoid().offset[2][0], humanoid().offset[2][1], humanoid().offset[2][2]), 1e-12);
}

class CmuRetarget : public ::testing::TestWithParam<const char*> {};

TEST_P(CmuRetarget, BonesFollowTheSourceAndFeetTouchTheFloor) {
  const BvhMotion m = load_bvh(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/" + GetParam() + ".bvh");
  const RetargetConfig config = cmu_retarget_config();
  const RetargetedMotion r = retarget_bvh(m, humanoid(), config);
  ASSERT_EQ(r.frame_count, m.frame_count - 1);
  // Leg ratio: humanoid hip-knee-ankle (~0.78 m) over the subject's (~14-16 units of 5.6 cm).
  EXPECT_GT(r.root_scale, 0.8);
  EXPECT_LT(r.root_scale, 1.1);
  // Single-child bones whose source bone has length: SMPL joint -> (child, source joint, source child).
  const std::pair<int, int> bones[] = {{1, 2}, {2, 3}, {3, 4}, {5, 6}, {6, 7}, {7, 8}, {9, 10}, {10, 11},
                                       {12, 13}, {14, 15}, {15, 16}, {16, 17}, {19, 20}, {20, 21}, {21, 22}};
  double worst = 0.0, lowest = 1e9;
  int near_floor = 0;
  for (int t = 0; t < r.frame_count; ++t) {
    const BvhGlobalPose source = bvh_forward_kinematics(m.skeleton, m.frame(t + 1));
    const SmplPose pose = r.pose(humanoid(), t);
    for (const auto& [j, c] : bones) {
      const int sj = m.skeleton.find_joint(config.source_joint[static_cast<std::size_t>(j)]);
      const int sc = m.skeleton.find_joint(config.source_joint[static_cast<std::size_t>(c)]);
      // Only a direct child is rigid in its parent's frame, so only then must the bone follow.
      ASSERT_EQ(m.skeleton.joints[static_cast<std::size_t>(sc)].parent, sj) << kSmplJointNames[static_cast<std::size_t>(j)];
      const Vec3 source_bone = quat_rotate(kRx90, sub(source.joint_position[static_cast<std::size_t>(sc)],
                                                      source.joint_position[static_cast<std::size_t>(sj)]));
      worst = std::max(worst, angle_between(sub(pose.position[static_cast<std::size_t>(c)], pose.position[static_cast<std::size_t>(j)]),
                                            source_bone));
    }
    const double foot = lowest_foot_height(humanoid(), pose);
    lowest = std::min(lowest, foot);
    near_floor += foot < 0.03 ? 1 : 0;
    // The head stays above the pelvis (no clip here lies down or does a handstand).
    EXPECT_GT(pose.position[13][2], pose.position[0][2]) << "frame " << t;
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_NEAR(lowest, 0.0, 1e-9);  // grounded: the lowest foot point of the clip is on the floor
  // ...and a foot within 3 cm of it in most frames (runs and jumps fly; measured 47-100%; see the
  // quality table in docs/motion-data.md for what is still missing for a 2 cm contact check).
  EXPECT_GT(near_floor, r.frame_count * 2 / 5);
  EXPECT_NEAR(r.root_position[0][0], 0.0, 1e-12);  // recentred
  EXPECT_NEAR(r.root_position[0][1], 0.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Bundled, CmuRetarget,
                         ::testing::Values("07_01", "35_17", "16_07", "16_27", "115_02", "13_32", "115_06", "10_06",
                                           "80_10", "83_66"));

TEST(Retarget, WalkLooksLikeAWalk) {
  const BvhMotion m = load_bvh(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/07_01.bvh");
  const RetargetedMotion r = retarget_bvh(m, humanoid(), cmu_retarget_config());
  double low = 1e9, high = -1e9;
  for (const Vec3& p : r.root_position) {
    low = std::min(low, p[2]);
    high = std::max(high, p[2]);
  }
  // Pelvis of a 0.78 m leg (0.94 m high at rest) while walking; 2.6 s of walking covers metres.
  EXPECT_GT(low, 0.75);
  EXPECT_LT(high, 1.05);  // above the 0.94 m rest height only on tiptoe at toe-off
  const Vec3& end = r.root_position.back();
  EXPECT_GT(std::hypot(end[0], end[1]), 1.5);
}

TEST(RetargetConfigFile, ShippedCmuFileEqualsTheBuiltIn) {
  const RetargetConfig file =
      load_retarget_config(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/retarget.cfg", RetargetConfig{});
  const RetargetConfig built_in = cmu_retarget_config();
  EXPECT_EQ(file.source_joint, built_in.source_joint);
  EXPECT_EQ(file.unit_scale, built_in.unit_scale);
  EXPECT_EQ(file.up, built_in.up);
  EXPECT_EQ(file.forward, built_in.forward);
  EXPECT_EQ(file.root_scale, built_in.root_scale);
  EXPECT_EQ(file.first_frame, built_in.first_frame);
  EXPECT_EQ(file.recentre, built_in.recentre);
  EXPECT_EQ(file.match_feet, built_in.match_feet);
  EXPECT_EQ(file.ground, built_in.ground);
}

TEST(RetargetConfigFile, OverridesAndErrors) {
  const RetargetConfig c = parse_retarget_config("# tweak\nmap L_Hand -\nmap Head Head Top  \nup_axis -z\nforward_axis y\nroot_scale 1.5\n", "my.cfg");
  EXPECT_TRUE(c.source_joint[18].empty());
  EXPECT_EQ(c.source_joint[13], "Head Top");
  EXPECT_EQ(c.source_joint[1], "LeftUpLeg");  // untouched default
  EXPECT_EQ(c.up, (Vec3{0, 0, -1}));
  EXPECT_EQ(c.forward, (Vec3{0, 1, 0}));
  EXPECT_EQ(c.root_scale, 1.5);
  const auto expect_error = [](const std::string& text, long line, const std::string& fragment) {
    try {
      parse_retarget_config(text, "my.cfg");
      ADD_FAILURE() << "no error for " << text;
    } catch (const MotionFileError& error) {
      EXPECT_EQ(error.line(), line) << error.what();
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
      EXPECT_EQ(std::string(error.what()).rfind("my.cfg:", 0), 0u) << error.what();
    }
  };
  expect_error("\nmap L_Foot LeftFoot\n", 2, "expected an SMPL joint name");
  expect_error("unit_scale -1\n", 1, "expected a number");
  expect_error("up_axis w\n", 1, "[+-]x, y or z");
  expect_error("ground maybe\n", 1, "plane, lowest or off");
  expect_error("recentre 1\n", 1, "true or false");
  expect_error("scale 2\n", 1, "expected a key");
  expect_error("map Head\n", 1, "source joint name");
  expect_error("up_axis z\n", 0, "different axes");
  // A mapped joint the skeleton lacks is named when retargeting.
  RetargetConfig bad = cmu_retarget_config();
  bad.source_joint[13] = "Skull";
  const BvhMotion m = load_bvh(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/13_32.bvh");
  try {
    retarget_bvh(m, humanoid(), bad);
    ADD_FAILURE() << "no error";
  } catch (const MotionFileError& error) {
    EXPECT_NE(std::string(error.what()).find("'Skull' (mapped to SMPL 'Head'"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace mpyr::humanoid
