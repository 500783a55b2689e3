// Grounding of a retargeted SMPL motion: puts the lowest foot point on the floor z = 0, either by
// one vertical shift for the whole clip or by first levelling a capture floor that is inclined.
#pragma once

#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::humanoid {

struct RetargetedMotion;

enum class Grounding : unsigned char {
  Off,     // leave heights as the source gives them
  Lowest,  // one shift: the lowest foot point over the clip touches z = 0
  Plane,   // fit the floor the feet rest on as a plane (height linear in the root's x, y), remove
           // it, then shift as Lowest. Captures whose floor drifts by centimetres (07_01 rises
           // ~5 cm over 3.5 m) keep their feet on the ground all along.
};

// Returns the fitted floor slope (dz/dx, dz/dy) for Plane, zeros otherwise.
Vec3 ground_motion(RetargetedMotion& motion, const SmplSkeleton& skeleton, Grounding mode);

}  // namespace mpyr::humanoid
