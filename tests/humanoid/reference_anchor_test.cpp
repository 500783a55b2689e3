// Re-anchoring a reference (humanoid/reference_anchor.hpp) on bundled clip frames: the identity
// anchor changes no bit; anchor_onto puts the reference Pelvis on the humanoid's floor position
// and heading; the motion is rigid (heights, body distances, speeds, unit rotations and the local
// hinge angles stay).
#include "humanoid/reference_anchor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "humanoid/motion_set_file.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

const MotionLibrary& bundled() {
  static const MotionLibrary library(
      load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"),
      testing::humanoid_model());
  return library;
}

// env 0: clip 1 at 0.3 s (the reference), env 1: clip 4 at 1.0 s (where the humanoid is)
MotionFrameBatch frames() {
  MotionFrameBatch batch;
  const std::vector<int> clips = {1, 4};
  const std::vector<double> times = {0.3, 1.0};
  bundled().sample(clips, times, batch);
  return batch;
}

double norm(const MotionFrameBatch& f, const MotionFrameBatch::Field& field, int body, int env) {
  double s = 0.0;
  for (int a = 0; a < 3; ++a) s += f.at(field, 3 * body + a, env) * f.at(field, 3 * body + a, env);
  return std::sqrt(s);
}

TEST(ReferenceAnchor, TheIdentityChangesNothing) {
  const MotionFrameBatch before = frames();
  MotionFrameBatch after = before;
  apply_anchor(HorizontalAnchor{}, after, 0);
  EXPECT_EQ(after.body_position, before.body_position);
  EXPECT_EQ(after.body_rotation, before.body_rotation);
  EXPECT_EQ(after.body_linear_velocity, before.body_linear_velocity);
  EXPECT_EQ(after.body_angular_velocity, before.body_angular_velocity);
}

TEST(ReferenceAnchor, PutsTheReferencePelvisOnTheHumanoidsRigidly) {
  const MotionFrameBatch before = frames();
  MotionFrameBatch after = before;
  const HorizontalAnchor anchor = anchor_onto(before, 0, before, 1);
  EXPECT_GT(std::fabs(anchor.yaw), 1e-3);  // the two clips face different ways here
  apply_anchor(anchor, after, 0);
  EXPECT_NEAR(after.at(after.body_position, 0, 0), before.at(before.body_position, 0, 1), 1e-12);
  EXPECT_NEAR(after.at(after.body_position, 1, 0), before.at(before.body_position, 1, 1), 1e-12);
  const double turn =
      std::remainder(root_heading(after, 0) - root_heading(before, 1), 2.0 * std::numbers::pi);
  EXPECT_NEAR(turn, 0.0, 1e-9);
  for (int b = 0; b < 24; ++b) {
    EXPECT_DOUBLE_EQ(after.at(after.body_position, 3 * b + 2, 0),
                     before.at(before.body_position, 3 * b + 2, 0));  // heights
    EXPECT_NEAR(norm(after, after.body_linear_velocity, b, 0),
                norm(before, before.body_linear_velocity, b, 0), 1e-12);
    EXPECT_NEAR(norm(after, after.body_angular_velocity, b, 0),
                norm(before, before.body_angular_velocity, b, 0), 1e-12);
    double unit = 0.0;
    for (int k = 0; k < 4; ++k)
      unit +=
          after.at(after.body_rotation, 4 * b + k, 0) * after.at(after.body_rotation, 4 * b + k, 0);
    EXPECT_NEAR(unit, 1.0, 1e-12);
    for (int c = 0; c < 24; ++c) {  // distances between bodies
      double d_after = 0.0, d_before = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double x = after.at(after.body_position, 3 * b + a, 0) -
                         after.at(after.body_position, 3 * c + a, 0);
        const double y = before.at(before.body_position, 3 * b + a, 0) -
                         before.at(before.body_position, 3 * c + a, 0);
        d_after += x * x;
        d_before += y * y;
      }
      EXPECT_NEAR(std::sqrt(d_after), std::sqrt(d_before), 1e-12);
    }
  }
  EXPECT_EQ(after.hinge_angle, before.hinge_angle);
  EXPECT_EQ(after.hinge_velocity, before.hinge_velocity);
  // env 1 is untouched
  for (int c = 0; c < 72; ++c)
    EXPECT_EQ(after.at(after.body_position, c, 1), before.at(before.body_position, c, 1));
}

}  // namespace
}  // namespace mpyr::humanoid
