// Latent transition (paper, "Multi-Level Motion Editing and Reuse"; issue 15): one closed-loop
// rollout that tracks a sequence of clips through level M's latents, switching clip every
// `segment_steps` control steps. The humanoid starts on the first clip's reference state at time
// 0; in segment k the latent at each level-M boundary is the tracking encoder's mean
// (pyramid/clip_encoder.hpp) for clip k's reference played from its time 0 at the segment's
// first step, re-anchored there (humanoid/reference_anchor.hpp): its time-0 Pelvis put where the
// humanoid's is, facing the same way (the first segment is not re-anchored: the humanoid starts on
// that reference). Per segment: whether it fell (Pelvis below kFallenRootHeight), the mean body
// distance to the segment's reference after its first H_M steps, and the mean root speed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/motion_features.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::pyramid {

struct TransitionConfig {
  int level = 1;
  std::string clips = "35_17,80_10,35_17,16_07,35_17";  // names; a clip may come again
  int segment_steps = 30;  // control steps per segment: a multiple of H_M, at least 2 H_M
  uint64_t seed = 1;
};

struct TransitionSegment {
  std::string clip;
  int first_step = 0, end_step = 0;   // control steps [first_step, end_step) of the rollout
  double anchor_yaw = 0.0;            // rad: the turn that re-anchored the clip (0 for the first)
  MotionFeatures features;            // over the segment's steps
  double distance = 0.0;              // m: mean body distance to the reference after H_M steps
  double reference_root_speed = 0.0;  // m/s: the reference's, over the same steps as features
  // The physics diverged in this segment or before it (the engine flagged the lane and the env
  // restarted: pyramid/probe_rollout.hpp); the figures stop at the last valid state.
  bool diverged = false;
};

struct TransitionResult {
  int level = 0, horizon = 0, segment_steps = 0;
  std::vector<TransitionSegment> segments;
  bool stable = true;   // no segment fell or diverged
  int diverged_at = 0;  // the control step (1 ..) in which the physics diverged; 0: never
  // Body positions after each control step, [steps][72] (humanoid::MotionFrameBatch order).
  std::vector<std::vector<double>> positions;
};

// Throws std::invalid_argument for a level the pyramid lacks, an unknown clip name or no clips,
// or segment_steps that is not a multiple of H_M of at least 2 H_M. recording: a trajectory of
// the rollout with the segment's (re-anchored) reference as a ghost.
TransitionResult transition_latents(const engine::Model& model,
                                    std::shared_ptr<const humanoid::MotionLibrary> motions,
                                    rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                                    const TransitionConfig& config,
                                    const std::optional<std::string>& recording = std::nullopt);

// {"level": .., "segment_steps": .., "stable": .., "segments": [{"clip": .., "fell": .., ..}]}
std::string transition_json(const TransitionResult& result);

}  // namespace mpyr::pyramid
