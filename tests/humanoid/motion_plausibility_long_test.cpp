// The plausibility checks on the default bundled motion set, rebuilt here from the BVH
// clips through the import pipeline: stance feet on the ground within 2 cm, no collision shape
// below the floor by more than 2 cm, bone lengths equal to the humanoid's.
// Labelled long because it is a known failure: the root-height pinning puts the lower stance foot
// on the floor, but in double stance the other foot still hovers, up to 4.6 cm (115_06; 3.2-4.5 cm
// on 07_01, 10_06, 16_07, 16_27, 80_10, 83_66; measured, docs/motion-data.md). Leg IK would fix it.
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
