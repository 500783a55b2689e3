// Synthetic motion sets of any size for the motion-library benchmarks (issue 18, AMASS-sized
// sets): N walking clips of 8-12 s at 30 Hz, a pure function of (model, N, seed).
#pragma once

#include <cstdint>

#include "engine/model.hpp"
#include "humanoid/motion_clip.hpp"

namespace mpyr::bench {

constexpr std::uint64_t kSyntheticSeed = 18;

// The SMPL humanoid the sets are made for: assets/smpl_humanoid.xml of this source tree (the
// benches have no compile-time source directory), or the file MPYR_MODEL names.
const engine::Model& humanoid_model();

// Clip c walks from the origin in a heading and at a speed (0.5-1.5 m/s) drawn from (seed, c),
// the Pelvis at ~0.92 m with a gait bob and sway; each hinge is its mean over the bundled CMU
// clips plus three harmonics of the gait frequency whose spread is that of the CMU clips, the
// legs in antiphase, clamped to the model's joint range. Clip names are "synth_00000", ...
// With `grounded`, every frame's Pelvis height is then set so that the lowest collision shape
// touches the floor (one foot always down, as in walking; costs a forward kinematics pass as
// long as building the library); without, the Pelvis bobs at ~0.92 m and the feet go up to
// ~10 cm into the floor, which costs the library the same.
humanoid::MotionSet synthetic_motion_set(const engine::Model& model, int clips,
                                         std::uint64_t seed = kSyntheticSeed,
                                         bool grounded = false);

}  // namespace mpyr::bench
