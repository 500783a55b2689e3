// Transitions in the tracking task: an episode's reference switches to another clip mid-episode,
// at the frame of that clip whose pose is closest to the reference's at the switch, placed on the
// floor where the reference is and turned to its heading (a rigid yaw-and-translation "anchor" of
// the new clip). With ten clips a humanoid's state nearly tells which clip plays and what comes
// next; switches make the same states lead to different motions, which a latent that encodes the
// goal has to tell apart (docs/teacher.md, "Transitions").
#pragma once

#include <cstdint>
#include <vector>

#include "humanoid/motion_library.hpp"
#include "humanoid/reference_anchor.hpp"

namespace mpyr::rl {

// A share of episodes (drawn per (env, episode) from the seed) switches clip every
// [earliest_step, latest_step] control steps (uniform), as long as the episode lasts.
struct ReferenceSwitchConfig {
  double share = 0.0;
  int earliest_step = 20;
  int latest_step = 60;
  bool operator==(const ReferenceSwitchConfig&) const = default;
};

// One stretch of an episode's reference: clip `clip` from `start_time` (s) at control step
// `start_step`, placed on the floor by `anchor` (humanoid/reference_anchor.hpp; a switch's anchor
// has from = 0: p -> Rz(yaw) p + to).
struct ReferenceSegment {
  int clip = 0;
  double start_time = 0.0;
  int start_step = 0;
  humanoid::HorizontalAnchor anchor;
  bool operator==(const ReferenceSegment&) const = default;
};

// Pose features of every frame of every clip (body positions relative to the root in the root's
// heading frame), for finding where a switch lands.
class ClipMatcher {
 public:
  explicit ClipMatcher(const humanoid::MotionLibrary& library);
  // The time of the frame of `clip` closest to the pose of env `env` of `frames` (the sum over
  // bodies of squared root-relative heading-frame position differences), among the frames that
  // leave at least `tail` seconds of the clip (all of them when none does).
  double closest_time(int clip, const humanoid::MotionFrameBatch& frames, int env, double tail) const;
  // The same feature distance for a frame of a clip (tests).
  double distance(int clip, int frame, const humanoid::MotionFrameBatch& frames, int env) const;

 private:
  const humanoid::MotionLibrary* library_;
  std::vector<std::vector<double>> features_;  // per clip: frames x 72
};

// The segment that follows `current` at control step `step`: clip `clip` (another than the
// current one) at the frame closest to `at_switch` (env `env`: the current segment's reference at
// that step, anchored), anchored so that its root lies under `at_switch`'s root and faces the same
// way. `control_dt` converts steps to time.
ReferenceSegment plan_switch(const humanoid::MotionLibrary& library, const ClipMatcher& matcher, int clip, int step,
                             const humanoid::MotionFrameBatch& at_switch, int env, double control_dt);

}  // namespace mpyr::rl
