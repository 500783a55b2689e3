// ContactSet: the contact slots of one lane block, filled by detect_contacts() and consumed by
// solve_contacts(). Each lane (environment) compacts its own active contacts into slots
// 0..count-1; slot k of different lanes may involve different bodies, hence per-lane body ids.
// The slots grow with the block's contacts (StepConfig::max_contacts = 0), so no candidate is
// dropped; a slot no lane uses is inactive everywhere and contributes exact zeros downstream, so
// how many slots a workspace holds never changes a result.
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
  std::vector<ContactSlot<L>> slots;  // grows as contacts need (or up to a fixed cap)
  // Counters are kept in the lane type (exact for small integers) so that they compare with
  // distances in the same mask type.
  L count;                            // per lane, <= slots.size()
  L overflow;                         // per lane: candidates dropped this step
  int max_count = 0;                  // max over the lanes of count (uniform bound for loops)
};

// An empty slot: inactive in every lane, no candidate.
template <class L>
void clear_slot(ContactSlot<L>& s) {
  const L zero = splat<L>(0.0);
  s.active = zero;
  s.id = splat<L>(-1.0);
  s.body_a = zero;
  s.body_b = zero;
  s.position = {zero, zero, zero};
  s.normal = splat3<L>(0.0, 0.0, 1.0);
  s.distance = zero;
  s.friction = zero;
}

}  // namespace mpyr::engine
