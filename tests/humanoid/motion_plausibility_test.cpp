// The plausibility checks on the default bundled motion set, rebuilt here from the BVH
// clips through the import pipeline: stance feet on the ground within 2 cm, no collision shape
// below the floor by more than 2 cm, bone lengths equal to the humanoid's.
// Stance feet are put on the floor by root pinning and then leg IK (humanoid/leg_ik.hpp) at the
// library's frame rate; measured: stance feet within 0.10 cm on every clip (they hovered up to
// 4.6 cm with pinning alone), lowest body point -0.00 cm, bone error 0 (docs/motion-data.md).
// Runs in well under a second, so it is in the default suite.
#include <gtest/gtest.h>

#include "humanoid/motion_import.hpp"
#include "humanoid/motion_quality.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

class Plausibility : public ::testing::TestWithParam<std::string> {};

TEST_P(Plausibility, FeetGroundAndBones) {
  MotionSet set;
  set.clips.push_back(import_motion_file(testing::bundled_clip_path(GetParam()), testing::humanoid_skeleton(), ImportOptions{}));
  const MotionLibrary library(std::move(set), testing::humanoid_model());
  const ClipQuality q = clip_quality(library, 0, testing::humanoid_model());
  EXPECT_LE(q.contact_height_max, 0.02) << "stance foot above the floor";
  EXPECT_GE(q.lowest_point, -0.02) << q.lowest_body << " below the floor at frame " << q.lowest_frame;
  EXPECT_LT(q.bone_length_error_max, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Bundled, Plausibility, ::testing::ValuesIn(testing::bundled_clip_names()));

}  // namespace
}  // namespace mpyr::humanoid
