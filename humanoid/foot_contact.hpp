// Foot contacts of a humanoid motion and stance-foot pinning: a foot is in contact while its lowest
// point is near the floor and it barely moves horizontally; pinning lowers the root per frame so
// the lowest foot point of a contact frame is on the floor (docs/motion-data.md, "Foot contacts").
#pragma once

#include <array>
#include <vector>

#include "humanoid/retarget.hpp"

namespace mpyr::humanoid {

struct FootContactOptions {
  double max_height = 0.05;  // m: lowest point of the foot (ankle and toe shapes) above the floor
  double max_speed = 0.4;    // m/s: horizontal speed of the slower of the foot's ankle and toe origins
};

// Per frame, per foot (0 = left, 1 = right): in contact or not. Speeds by central differences.
std::vector<std::array<bool, 2>> detect_foot_contacts(const RetargetedMotion& motion, const SmplSkeleton& smpl,
                                                      const FootContactOptions& options = {});

// Lowers (or raises) the root of each frame with a contact so that frame's lowest foot point is on
// z = 0; frames without contact (flight) take the shift interpolated linearly between the nearest
// contact frames, so the root trajectory stays continuous, but never so low that a foot goes
// below the floor. Returns the per-frame shifts (m).
std::vector<double> pin_stance_feet(RetargetedMotion& motion, const SmplSkeleton& smpl, const FootContactOptions& options = {});

}  // namespace mpyr::humanoid
