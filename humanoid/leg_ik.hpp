// Two-bone leg IK for stance feet: after root-height pinning (foot_contact.hpp) the lower stance
// foot is on the floor, but in double stance the other one keeps whatever hover the source and the
// humanoid's leg proportions gave it. This step moves each stance foot vertically onto the floor by
// changing that leg's hip, knee and ankle local rotations, lowering the root only where a straight
// leg would not reach (docs/motion-data.md, "Leg IK").
#pragma once

#include <array>
#include <vector>

#include "humanoid/foot_contact.hpp"
#include "humanoid/retarget.hpp"

namespace mpyr::humanoid {

struct LegIkOptions {
  FootContactOptions contacts;  // which foot-frames are stance (the same rule as the quality report)
  // Contact foot-frames whose lowest point is at most this far above z = 0 are left as they are
  // (a sub-millimetre hover is not worth a change of the leg); below the floor is always solved.
  double tolerance = 0.001;  // m
  // The correction fades to zero over this many frames on each side of a contact phase (linearly),
  // so a foot that leaves or reaches the floor does not jump by its hover height in one frame.
  int blend_frames = 3;
  // Lowering a foot near a contact phase can bring it under the contact height; contacts are then
  // detected again on the result and the correction recomputed, at most this many times.
  int max_passes = 6;
  // Where a stance leg cannot reach the floor even straight (the humanoid's legs are shorter than
  // the source's in that pose), lower the root just enough, spread over root_blend_frames on each
  // side. Off: such feet stay as high as a straight leg leaves them.
  bool lower_root = true;
  int root_blend_frames = 6;
};

struct LegIkReport {
  int corrected_foot_frames = 0;  // foot-frames whose leg was changed (contact and blend frames)
  int contact_foot_frames = 0;    // foot-frames in contact on the result
  double max_correction = 0.0;    // m: largest |vertical move| asked of a foot
  // m: largest |lowest foot point| left on a contact foot-frame (legs that cannot reach the floor
  // even straight, or a correction the tolerance skipped).
  double max_residual = 0.0;
  double max_root_drop = 0.0;     // m: largest lowering of the root (lower_root)
  int passes = 0;
};

// Moves the foot of `side` (0 = left, 1 = right) of frame `frame` down by `drop` metres (up when
// negative): the hip joint position stays, the knee turns about its own x hinge axis until the
// hip-ankle distance matches the target's (clamped to what the leg reaches), the hip turns by the
// smallest rotation that points the leg at the target ankle position, and the ankle's local
// rotation compensates so the foot keeps its world orientation. Only the knee's x hinge angle
// changes at the knee. Returns the distance (m) between the reached and the target ankle position.
double move_foot_vertically(RetargetedMotion& motion, const SmplSkeleton& smpl, int frame, int side, double drop);

// Puts every stance foot (per foot and frame, by options.contacts) on the floor with
// move_foot_vertically, blending the correction over options.blend_frames at contact boundaries.
// The root only comes down where a stance leg cannot reach (lower_root). Run after pin_stance_feet and on the motion at the clip's final frame
// rate, so the contacts found here are the ones the quality report finds.
LegIkReport pin_stance_feet_ik(RetargetedMotion& motion, const SmplSkeleton& smpl, const LegIkOptions& options = {});

}  // namespace mpyr::humanoid
