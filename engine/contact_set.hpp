// ContactSet: the fixed contact slots of one lane block, filled by detect_contacts() and consumed
// by solve_contacts(). Each lane (environment) compacts its own active contacts into slots
// 0..count-1; slot k of different lanes may involve different bodies, hence per-lane body ids.
#pragma once

#include <vector>

#include "engine/lane_math.hpp"

namespace mpyr::engine {

template <class L>
struct ContactSlot {
  L active;          // 1 where the slot holds a contact, else 0
  L id;              // which candidate of which pair (stable across steps): matches warm starts
  L body_a, body_b;  // body ids (small integers held exactly in the lane type); the normal points
                     // from body_a's geom to body_b's geom
  Vec3<L> position;  // world
  Vec3<L> normal;    // world, unit
  L distance;        // signed surface distance minus margins (m); negative = penetration
  L friction;        // sliding friction coefficient
};

template <class L>
struct ContactSet {
  std::vector<ContactSlot<L>> slots;  // max_contacts
  // Counters are kept in the lane type (exact for small integers) so that they compare with
  // distances in the same mask type.
  L count;                            // per lane, <= slots.size()
  L overflow;                         // per lane: candidates dropped this step
  int max_count = 0;                  // max over the lanes of count (uniform bound for loops)
};

}  // namespace mpyr::engine
