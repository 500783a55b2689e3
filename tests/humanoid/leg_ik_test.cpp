// Stance-foot leg IK (humanoid/leg_ik.hpp): one foot moved on a real frame keeps the hip, the
// foot's world orientation, the foot's horizontal position, the knee's y/z hinges and everything
// outside the leg; a target out of reach is clamped on the vertical; on every bundled clip the
// imported motion has its stance feet on the floor, the correction has no pops, and the engine's
// forward kinematics of the decomposed hinge angles still reproduces the IK'd motion within 1 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/block_data.hpp"
#include "engine/kinematics.hpp"
#include "engine/tree_layout.hpp"
#include "humanoid/hinge_angles.hpp"
#include "humanoid/leg_ik.hpp"
#include "humanoid/motion_import.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

using testing::humanoid_skeleton;

double distance(const Vec3& a, const Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// The deepest frame of 115_06 (squat pick-up): both feet down, both knees bent.
RetargetedMotion squat_frame() {
  const RetargetedMotion& clip = testing::retargeted_clip("115_06");
  RetargetedMotion one = clip;
  int f = 0;
  for (int g = 0; g < clip.frame_count; ++g)
    if (clip.root_position[static_cast<std::size_t>(g)][2] < clip.root_position[static_cast<std::size_t>(f)][2]) f = g;
  one.frame_count = 1;
  one.root_position = {clip.root_position[static_cast<std::size_t>(f)]};
  one.root_rotation = {clip.root_rotation[static_cast<std::size_t>(f)]};
  const auto joints = clip.joints(f);
  one.joint_rotation.assign(joints.begin(), joints.end());
  return one;
}

TEST(LegIk, MovesOneFootStraightDownAndKeepsTheRest) {
  const SmplSkeleton& smpl = humanoid_skeleton();
  for (int side = 0; side < 2; ++side) {
    for (const double drop : {0.03, -0.02}) {
      RetargetedMotion motion = squat_frame();
      const SmplPose before = motion.pose(smpl, 0);
      const double residual = move_foot_vertically(motion, smpl, 0, side, drop);
      const SmplPose after = motion.pose(smpl, 0);
      const int hip = side == 0 ? 1 : 5, knee = hip + 1, ankle = hip + 2, toe = hip + 3;
      const auto u = [](int j) { return static_cast<std::size_t>(j); };
      EXPECT_LT(residual, 1e-12) << side << " " << drop;
      // The ankle moved by exactly -drop along z, the foot keeps its world orientation, so every
      // foot point (toe included) moves by the same vector and the lowest point by -drop.
      const Vec3 expected = {before.position[u(ankle)][0], before.position[u(ankle)][1], before.position[u(ankle)][2] - drop};
      EXPECT_LT(distance(after.position[u(ankle)], expected), 1e-9);
      EXPECT_LT(quat_angle_between(after.rotation[u(ankle)], before.rotation[u(ankle)]), 1e-9);
      EXPECT_LT(quat_angle_between(after.rotation[u(toe)], before.rotation[u(toe)]), 1e-9);
      EXPECT_NEAR(lowest_foot_height(smpl, after, side), lowest_foot_height(smpl, before, side) - drop, 1e-9);
      EXPECT_LT(distance(after.position[u(hip)], before.position[u(hip)]), 1e-12);
      // Knee: only the x hinge changes (its y, z ranges are +-5.6 deg).
      const Vec3 knee_before = hinge_angles_from_rotation(squat_frame().joints(0)[u(knee - 1)]);
      const Vec3 knee_after = hinge_angles_from_rotation(motion.joints(0)[u(knee - 1)]);
      EXPECT_GT(std::abs(knee_after[0] - knee_before[0]), 1e-3);
      EXPECT_NEAR(knee_after[1], knee_before[1], 1e-9);
      EXPECT_NEAR(knee_after[2], knee_before[2], 1e-9);
      // Nothing outside the leg moves.
      for (int j = 0; j < kSmplJointCount; ++j) {
        if (j >= hip && j <= toe) continue;
        EXPECT_LT(distance(after.position[u(j)], before.position[u(j)]), 1e-12) << j;
        EXPECT_LT(quat_angle_between(after.rotation[u(j)], before.rotation[u(j)]), 1e-12) << j;
      }
    }
  }
}

TEST(LegIk, ClampsAnUnreachableTargetOnTheVertical) {
  const SmplSkeleton& smpl = humanoid_skeleton();
  RetargetedMotion motion = squat_frame();
  const SmplPose before = motion.pose(smpl, 0);
  const double residual = move_foot_vertically(motion, smpl, 0, 0, 1.0);  // a metre: past a straight leg
  const SmplPose after = motion.pose(smpl, 0);
  EXPECT_GT(residual, 0.01);
  EXPECT_LT(residual, 1.0);
  // The ankle went straight down as far as the leg reaches; its horizontal position is kept.
  EXPECT_NEAR(after.position[3][0], before.position[3][0], 1e-9);
  EXPECT_NEAR(after.position[3][1], before.position[3][1], 1e-9);
  EXPECT_NEAR(after.position[3][2], before.position[3][2] - (1.0 - residual), 1e-9);
  EXPECT_LT(quat_angle_between(after.rotation[3], before.rotation[3]), 1e-9);
}

class BundledLegIk : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledLegIk, StanceFeetOnTheFloorWithoutPopsAndExactHinges) {
  const SmplSkeleton& smpl = humanoid_skeleton();
  const std::string path = testing::bundled_clip_path(GetParam());
  ImportOptions no_ik;
  no_ik.leg_ik = false;
  const RetargetedMotion pinned = import_motion(path, smpl, no_ik);
  RetargetedMotion motion = pinned;
  const LegIkReport report = pin_stance_feet_ik(motion, smpl);
  ASSERT_EQ(motion.frame_count, pinned.frame_count);

  // Stance feet on the floor: within the solver's 1 mm tolerance wherever a leg reaches.
  EXPECT_LT(report.max_residual, 1.5e-3) << "passes " << report.passes;
  const auto contacts = detect_foot_contacts(motion, smpl);
  double worst_hover = 0.0, worst_hover_before = 0.0, worst_pop = 0.0;
  const auto before_contacts = detect_foot_contacts(pinned, smpl);
  for (int f = 0; f < motion.frame_count; ++f) {
    const SmplPose a = motion.pose(smpl, f), b = pinned.pose(smpl, f);
    for (int side = 0; side < 2; ++side) {
      if (contacts[static_cast<std::size_t>(f)][static_cast<std::size_t>(side)])
        worst_hover = std::max(worst_hover, std::abs(lowest_foot_height(smpl, a, side)));
      if (before_contacts[static_cast<std::size_t>(f)][static_cast<std::size_t>(side)])
        worst_hover_before = std::max(worst_hover_before, lowest_foot_height(smpl, b, side));
    }
    // Pops: IK's vertical correction of a foot (its lowest point before minus after) may change
    // between neighbouring frames by no more than the source foot's own height does (inside a
    // contact phase the correction follows the foot onto the floor) plus what the fades allow:
    // a foot correction of at most the 5 cm contact height over blend_frames + 1 = 4 steps, plus
    // a root drop of at most ~5 cm over root_blend_frames + 1 = 7 steps.
    if (f > 0) {
      const SmplPose ap = motion.pose(smpl, f - 1), bp = pinned.pose(smpl, f - 1);
      for (int side = 0; side < 2; ++side) {
        const double hb = lowest_foot_height(smpl, b, side), hbp = lowest_foot_height(smpl, bp, side);
        const double c = hb - lowest_foot_height(smpl, a, side), cp = hbp - lowest_foot_height(smpl, ap, side);
        worst_pop = std::max(worst_pop, std::abs(c - cp) - std::abs(hb - hbp));
      }
    }
    // The root only comes down; its horizontal path, orientation and the upper body stay.
    const auto uf = static_cast<std::size_t>(f);
    EXPECT_LE(motion.root_position[uf][2], pinned.root_position[uf][2]);
    EXPECT_EQ(motion.root_position[uf][0], pinned.root_position[uf][0]);
    EXPECT_EQ(motion.root_position[uf][1], pinned.root_position[uf][1]);
    EXPECT_EQ(motion.root_rotation[uf], pinned.root_rotation[uf]);
    for (int j = 9; j < kSmplJointCount; ++j)
      EXPECT_EQ(motion.joints(f)[static_cast<std::size_t>(j - 1)], pinned.joints(f)[static_cast<std::size_t>(j - 1)]);
  }
  EXPECT_LT(worst_hover, 1.5e-3);
  EXPECT_LT(worst_pop, 0.05 / 4 + 0.05 / 7);
  RecordProperty("stance_hover_before_m", std::to_string(worst_hover_before));
  RecordProperty("stance_hover_after_m", std::to_string(worst_hover));
  RecordProperty("worst_pop_m", std::to_string(worst_pop));
  std::printf("%s: stance hover before %.4f m, after %.4f m; foot moves up to %.4f m, root drop up to %.4f m, pop %.4f m, "
              "passes %d, %d foot-frames changed, %d in contact\n",
              GetParam().c_str(), worst_hover_before, worst_hover, report.max_correction, report.max_root_drop, worst_pop,
              report.passes, report.corrected_foot_frames, report.contact_foot_frames);

  // The engine's forward kinematics of the decomposed hinge angles reproduces the IK'd motion.
  const engine::Model& model = testing::humanoid_model();
  const HingeLayout layout = HingeLayout::build(model);
  const engine::TreeLayout tree = engine::TreeLayout::build(model);
  engine::Kinematics<double> kin;
  kin.resize(model);
  const std::vector<double> angles = hinge_angle_track(motion.joint_rotation, motion.frame_count);
  std::vector<double> qpos = model.qpos0;
  double worst_position = 0.0;
  for (int f = 0; f < motion.frame_count; ++f) {
    const auto uf = static_cast<std::size_t>(f);
    for (std::size_t k = 0; k < 3; ++k) qpos[k] = motion.root_position[uf][k];
    for (std::size_t k = 0; k < 4; ++k) qpos[3 + k] = motion.root_rotation[uf][k];
    for (std::size_t h = 0; h < kHingeCount; ++h) qpos[static_cast<std::size_t>(layout.qpos[h])] = angles[uf * kHingeCount + h];
    engine::forward_kinematics(model, tree, qpos.data(), kin);
    const SmplPose pose = motion.pose(smpl, f);
    for (std::size_t j = 0; j < kSmplJointCount; ++j) {
      const auto& p = kin.body_pos[static_cast<std::size_t>(layout.body[j])];
      worst_position = std::max(worst_position, std::hypot(p.x - pose.position[j][0], p.y - pose.position[j][1], p.z - pose.position[j][2]));
    }
  }
  EXPECT_LT(worst_position, 1e-3);  // the 1 mm
}

INSTANTIATE_TEST_SUITE_P(Bundled, BundledLegIk, ::testing::ValuesIn(testing::bundled_clip_names()));

}  // namespace
}  // namespace mpyr::humanoid
