// Transitions in the tracking task: an episode's reference switches to another clip mid-episode,
// at the frame of that clip whose pose and motion are closest to the reference's at the switch,
// placed on the floor where the reference is and turned to its heading (a rigid yaw-and-translation
// "anchor" of the new clip). Only transitions a humanoid can follow are taken: a switch goes to one
// of the clips whose closest frame lies within max_match_rms, and none happens when no clip does.
// With ten clips a humanoid's state nearly tells which clip plays and what comes next; switches
// make the same states lead to different motions, which a latent that encodes the goal has to tell
// apart (docs/teacher.md, "Transitions").
#pragma once

#include <cstdint>
#include <vector>

#include "humanoid/motion_library.hpp"
#include "humanoid/reference_anchor.hpp"

namespace mpyr::rl {

// A share of episodes (drawn per (env, episode) from the seed) tries to switch clip every
// [earliest_step, latest_step] control steps (uniform), as long as the episode lasts.
struct ReferenceSwitchConfig {
  double share = 0.0;
  int earliest_step = 20;
  int latest_step = 60;
  // m: root-mean-square over the 24 bodies of the match distance (ClipMatcher) a switch may have
  double max_match_rms = 0.1;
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

// Pose and motion features of every frame of every clip, for finding where a switch lands: per
// body its position relative to the root and kVelocityHorizon times its linear velocity, both in
// the root's heading frame (so two frames are close when the bodies are where they are and go
// where they go over the next tenth of a second).
class ClipMatcher {
 public:
  explicit ClipMatcher(const humanoid::MotionLibrary& library);
  static constexpr double kVelocityHorizon = 0.1;  // s
  struct Match {
    double time = 0.0;  // s, of the closest frame
    double rms = 0.0;   // m: sqrt(distance / 24)
  };
  // The frame of `clip` closest to env `env` of `frames` (the sum over the features of squared
  // differences), among the frames that leave at least `tail` seconds of the clip (all of them
  // when none does).
  Match closest(int clip, const humanoid::MotionFrameBatch& frames, int env, double tail) const;
  // The feature distance of a frame of a clip to env `env` of `frames`.
  double distance(int clip, int frame, const humanoid::MotionFrameBatch& frames, int env) const;

 private:
  const humanoid::MotionLibrary* library_;
  std::vector<std::vector<double>> features_;  // per clip: frames x 72
};

// Control steps a switch leaves, at least, of the clip it lands on.
inline constexpr int kSwitchTailSteps = 10;

// A clip a switch may go to and the time of its frame closest to the reference at the switch.
struct FeasibleSwitch {
  int clip = 0;
  double time = 0.0;
  bool operator==(const FeasibleSwitch&) const = default;
};
// The clips of `candidates` a switch from `at_switch` (env `env`) may go to: those whose closest
// frame, among the frames that leave `tail` seconds, lies within `max_rms`, in the order of
// `candidates`, each with that frame's time.
std::vector<FeasibleSwitch> feasible_switches(const ClipMatcher& matcher,
                                              const std::vector<int>& candidates,
                                              const humanoid::MotionFrameBatch& at_switch, int env,
                                              double tail, double max_rms);
// The segment a switch at control step `step` lands on: clip `landing.clip` from `landing.time`,
// anchored so that its root lies under the root of env `env` of `at_switch` (the current
// segment's reference at that step, anchored) and faces the same way.
ReferenceSegment plan_switch(const humanoid::MotionLibrary& library, const FeasibleSwitch& landing,
                             int step, const humanoid::MotionFrameBatch& at_switch, int env);

}  // namespace mpyr::rl
