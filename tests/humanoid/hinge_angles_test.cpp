// Hinge decomposition: hand-built x-y-z rotations decompose back to their angles, unwrapping
// keeps a track continuous past +-pi, and for every bundled clip the ENGINE's forward kinematics
// of the decomposed angles reproduces the retargeted joint positions (an independent kinematics).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/block_data.hpp"
#include "engine/kinematics.hpp"
#include "engine/tree_layout.hpp"
#include "humanoid/hinge_angles.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

using testing::humanoid_model;
using testing::humanoid_skeleton;

TEST(HingeAngles, DecomposesHandBuiltXyzRotations) {
  const Vec3 angles = {0.3, -0.7, 1.9};
  // R = Rx(a) Ry(b) Rz(c), composed here from single-axis rotations, not through euler_to_quat.
  const Quat q = quat_multiply(quat_multiply(quat_from_axis_rotation(0, angles[0]), quat_from_axis_rotation(1, angles[1])),
                               quat_from_axis_rotation(2, angles[2]));
  const Vec3 back = hinge_angles_from_rotation(q);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[static_cast<std::size_t>(k)], angles[static_cast<std::size_t>(k)], 1e-12);
  // A pure knee flexion about x is all in the first hinge.
  const Vec3 knee = hinge_angles_from_rotation(quat_from_axis_rotation(0, 1.2));
  EXPECT_NEAR(knee[0], 1.2, 1e-12);
  EXPECT_NEAR(knee[1], 0.0, 1e-12);
  EXPECT_NEAR(knee[2], 0.0, 1e-12);
}

TEST(HingeAngles, UnwrapsAcrossPi) {
  const Vec3 u = unwrap_angles({-3.1, 0.2, 3.1}, {3.1, 0.1, -3.0});
  EXPECT_NEAR(u[0], 2 * std::numbers::pi - 3.1, 1e-12);
  EXPECT_NEAR(u[1], 0.2, 1e-12);
  EXPECT_NEAR(u[2], 3.1 - 2 * std::numbers::pi, 1e-12);
  // A rotation about x at 0.5 rad per frame for 20 frames: the track grows linearly past pi.
  std::vector<Quat> rotations;
  for (int f = 0; f < 20; ++f)
    for (int j = 0; j < kSmplJointCount - 1; ++j) rotations.push_back(quat_from_axis_rotation(0, j == 1 ? 0.5 * f : 0.0));
  const std::vector<double> track = hinge_angle_track(rotations, 20);
  for (int f = 0; f < 20; ++f) EXPECT_NEAR(track[static_cast<std::size_t>(f * kHingeCount + 3)], 0.5 * f, 1e-9) << f;
}

TEST(HingeLayout, FindsTheMjcfHinges) {
  const engine::Model& model = humanoid_model();
  const HingeLayout layout = HingeLayout::build(model);
  EXPECT_EQ(layout.root_qpos, 0);
  // L_Knee_y (hinge 4) is the second joint of body L_Knee, range +-5.625 deg in the asset.
  EXPECT_EQ(model.joint_name[static_cast<std::size_t>(model.dof_joint[static_cast<std::size_t>(layout.dof[4])])], "L_Knee_y");
  EXPECT_NEAR(layout.range_upper[4], 5.625 * std::numbers::pi / 180, 1e-9);
  EXPECT_GE(layout.actuator[4], 0);
}

class BundledHinges : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledHinges, EngineKinematicsOfTheAnglesReproducesTheClip) {
  const RetargetedMotion& motion = testing::retargeted_clip(GetParam());
  const engine::Model& model = humanoid_model();
  const HingeLayout layout = HingeLayout::build(model);
  const engine::TreeLayout tree = engine::TreeLayout::build(model);
  engine::Kinematics<double> kin;
  kin.resize(model);
  const std::vector<double> angles = hinge_angle_track(motion.joint_rotation, motion.frame_count);
  double worst_position = 0.0, worst_angle = 0.0;
  std::vector<double> qpos = model.qpos0;
  for (int f = 0; f < motion.frame_count; ++f) {
    const auto uf = static_cast<std::size_t>(f);
    for (std::size_t k = 0; k < 3; ++k) qpos[k] = motion.root_position[uf][k];
    for (std::size_t k = 0; k < 4; ++k) qpos[3 + k] = motion.root_rotation[uf][k];
    for (std::size_t h = 0; h < kHingeCount; ++h) qpos[static_cast<std::size_t>(layout.qpos[h])] = angles[uf * kHingeCount + h];
    engine::forward_kinematics(model, tree, qpos.data(), kin);
    const SmplPose pose = motion.pose(humanoid_skeleton(), f);
    for (std::size_t j = 0; j < kSmplJointCount; ++j) {
      const auto& p = kin.body_pos[static_cast<std::size_t>(layout.body[j])];
      const auto& q = kin.body_quat[static_cast<std::size_t>(layout.body[j])];
      worst_position = std::max(worst_position, std::hypot(p.x - pose.position[j][0], p.y - pose.position[j][1], p.z - pose.position[j][2]));
      worst_angle = std::max(worst_angle, quat_angle_between({q.w, q.x, q.y, q.z}, pose.rotation[j]));
    }
    if (f > 0) {  // unwrapped: no hinge jumps by half a turn or more between source frames
      for (std::size_t h = 0; h < kHingeCount; ++h) {
        ASSERT_LT(std::abs(angles[uf * kHingeCount + h] - angles[(uf - 1) * kHingeCount + h]), std::numbers::pi) << f << " " << h;
      }
    }
  }
  EXPECT_LT(worst_position, 1e-3);  // the 1 mm
  EXPECT_LT(worst_angle, 1e-6);
  RecordProperty("worst_position_m", std::to_string(worst_position));
}

INSTANTIATE_TEST_SUITE_P(Bundled, BundledHinges, ::testing::ValuesIn(testing::bundled_clip_names()));

}  // namespace
}  // namespace mpyr::humanoid
