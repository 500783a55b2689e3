// From imported motion to library clips: resampling a retargeted motion to a common frame rate,
// hinge decomposition, AMASS poses onto the humanoid, and whole-file import of .bvh / .npz.
#pragma once

#include <string>

#include "humanoid/motion_clip.hpp"
#include "humanoid/npz.hpp"
#include "humanoid/retarget.hpp"

namespace mpyr::humanoid {

constexpr double kDefaultMotionFps = 30.0;  // the policy rate of the PHC setup

// The motion at times k / fps (k = 0, 1, ... while within the clip): root position lerped, root
// and joint rotations slerped between the two nearest source frames, then decomposed into hinge
// angles (unwrapped). Interpolating rotations before decomposing keeps the result exact for any
// rate ratio, where lerping Euler angles would not be near a wrap.
RetargetedMotion resample_motion(const RetargetedMotion& motion, double fps);
MotionClip clip_from_motion(const RetargetedMotion& motion_at_fps, const std::string& name);

// AMASS SMPL(-H/-X) poses onto the humanoid: the humanoid's body frames are SMPL's native axes
// (identity rest rotations below the Pelvis), so pose j is joint j's local rotation directly and
// `global_orient` the Pelvis orientation in the Z-up AMASS world. Hand joints 22, 23 that SMPL-H and
// SMPL-X do not have keep their rest. Grounded like a BVH clip (lowest foot point on z = 0).
RetargetedMotion amass_to_motion(const AmassMotion& amass, const SmplSkeleton& smpl, Grounding ground = Grounding::Lowest);

struct ImportOptions {
  double fps = kDefaultMotionFps;
  RetargetConfig config = cmu_retarget_config();  // BVH only
  bool pin_feet = true;                            // foot_contact.hpp: stance feet onto the floor
  // leg_ik.hpp, only with pin_feet: after resampling, each stance foot onto the floor by leg IK
  // (pinning alone leaves the higher foot of a double stance hovering).
  bool leg_ik = true;
};

// What an import read but did not use, for the caller to mention.
struct ImportReport {
  // An AMASS file had `betas` or `gender`: the clip is retargeted onto the humanoid's own body.
  bool ignored_body_shape = false;
};

// Loads a .bvh or .npz file (by extension), retargets, pins stance feet (root height), resamples,
// puts each stance foot on the floor by leg IK at the output rate, and decomposes.
// The clip name is the file name without directory and extension. `report`, when given, is filled.
MotionClip import_motion_file(const std::string& path, const SmplSkeleton& smpl, const ImportOptions& options,
                              ImportReport* report = nullptr);
// The same pipeline up to (not including) hinge decomposition: the motion at options.fps.
RetargetedMotion import_motion(const std::string& path, const SmplSkeleton& smpl, const ImportOptions& options,
                               ImportReport* report = nullptr);

}  // namespace mpyr::humanoid
