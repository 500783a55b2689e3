// PHC-style tracking terms over a batch of envs: proprioception s^p, reference observations
// (humanoid vs reference, heading-local), the tracking reward and the far-from-reference
// termination. Inputs are body-frame batches (MotionFrameBatch layout); layouts in docs/observations.md.
#pragma once

#include <cstdint>
#include <span>

#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

constexpr int kProprioceptionSize = 1 + 23 * 3 + 24 * 6 + 24 * 3 + 24 * 3;         // 358
constexpr int kReferenceObservationSize = 24 * 3 + 24 * 6 + 24 * 3 + 24 * 3 + 24 * 3 + 24 * 6;  // 576

// out: num_envs x 358, row-major (env e's observation at out[e * 358]).
void proprioception(const MotionFrameBatch& humanoid, std::span<float> out);
// out: num_envs x 576, row-major; `reference` is the reference at the next control step.
void reference_observation(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, std::span<float> out);
// Both for the envs with mask[e] != 0 (every env when mask is null), into rows of 934 floats:
// proprioception, then the reference observation; row e at out + e * 934, other rows untouched.
constexpr int kTrackingObservationSize = kProprioceptionSize + kReferenceObservationSize;  // 934
void tracking_observation(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, const std::uint8_t* mask, float* out);

struct TrackingRewardConfig {
  double weight_position = 0.5, weight_rotation = 0.3, weight_velocity = 0.1, weight_angular_velocity = 0.1;
  double scale_position = 100.0, scale_rotation = 10.0, scale_velocity = 0.1, scale_angular_velocity = 0.1;
  double termination_distance = 0.25;  // m: any body further than this from its reference ends the episode
  // Compare the mean body distance instead of the largest with termination_distance: PHC's
  // evaluator (UHC's condition, 0.5 m) uses the mean; training uses the largest.
  bool termination_by_mean = false;
};

// Per env: reward = sum_k w_k exp(-s_k e_k), e_k the mean over the 24 bodies of the squared error
// (position m^2, rotation angle rad^2, linear (m/s)^2 and angular (rad/s)^2 velocity); terminated
// = 1 when a body is further than termination_distance from its reference (or, with
// termination_by_mean, when the bodies are on average).
void tracking_reward(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, std::span<float> reward,
                     std::span<std::uint8_t> terminated, const TrackingRewardConfig& config = {});

}  // namespace mpyr::humanoid
