// BVH export of SMPL humanoid motion: a retargeted CMU clip written as BVH and read back gives the
// same joint rotations (<= 1e-4 rad) and the same world joint positions as the humanoid's own
// forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "humanoid/bvh_kinematics.hpp"
#include "humanoid/bvh_writer.hpp"
#include "humanoid/smpl_bvh_export.hpp"

namespace mpyr::humanoid {
namespace {

TEST(SmplBvhExport, RetargetedClipSurvivesWriteAndRead) {
  const SmplSkeleton smpl =
      smpl_skeleton_from_model(engine::load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"));
  const RetargetedMotion motion =
      retarget_bvh(load_bvh(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu/16_07.bvh"), smpl, cmu_retarget_config());
  const BvhMotion exported = smpl_motion_to_bvh(smpl, motion);
  const BvhMotion reread = parse_bvh(write_bvh(exported), "<exported>");
  ASSERT_EQ(reread.frame_count, motion.frame_count);
  ASSERT_EQ(reread.skeleton.joints.size(), 24u);
  EXPECT_EQ(reread.skeleton.joints[13].name, "Head");
  EXPECT_EQ(reread.skeleton.end_sites.size(), 5u);  // toes, head, hands
  EXPECT_NEAR(reread.frame_time, motion.frame_time, 1e-12);

  // BVH axes are the humanoid's native ones: world = Rx90 (BVH), and centimetres.
  const Quat rx90 = {std::sqrt(0.5), std::sqrt(0.5), 0, 0};
  double worst_rotation = 0.0, worst_position = 0.0;
  for (int f = 0; f < motion.frame_count; ++f) {
    const SmplPose pose = motion.pose(smpl, f);
    const BvhGlobalPose bvh = bvh_forward_kinematics(reread.skeleton, reread.frame(f));
    for (std::size_t j = 0; j < kSmplJointCount; ++j) {
      const Vec3 p = quat_rotate(rx90, bvh.joint_position[j]);
      for (int a = 0; a < 3; ++a) worst_position = std::max(worst_position, std::fabs(0.01 * p[a] - pose.position[j][a]));
      worst_rotation = std::max(worst_rotation, quat_angle_between(quat_multiply(rx90, bvh.joint_rotation[j]), pose.rotation[j]));
    }
    for (std::size_t j = 1; j < kSmplJointCount; ++j)
      worst_rotation = std::max(worst_rotation, quat_angle_between(bvh_local_rotation(reread.skeleton.joints[j], reread.frame(f)),
                                                                   motion.joints(f)[j - 1]));
  }
  EXPECT_LE(worst_rotation, 1e-4);
  EXPECT_LE(worst_position, 1e-5);  // 1e-6 cm printing, accumulated over the chain
}

}  // namespace
}  // namespace mpyr::humanoid
