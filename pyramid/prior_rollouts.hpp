// Random rollouts through the frozen pyramid (paper, "Motion Naturalness from Sampling and
// Traversal"): latents drawn from a level's learned prior p_l(z | s^p) at its decision boundaries,
// decoded into PD targets, no reference to follow and no termination; starts are reference
// states of the bundled clips (seeded). Per rollout: XY path length of the root, mean root speed,
// action delta (mean |a_t - a_(t-1)| over hinges and steps), minimum root height and whether the
// root fell below the fall height.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/tracking_controller.hpp"
#include "rl/tracking_evaluator.hpp"

namespace mpyr::pyramid {

struct SampleRolloutSummary {
  int level = 1, rollouts = 0, steps = 0;
  double path_mean_m = 0.0, path_std_m = 0.0;
  double speed_mean_m_s = 0.0;
  double action_delta = 0.0;
  double min_root_height_m = 0.0;       // the lowest over all rollouts
  double min_root_height_mean_m = 0.0;  // mean over rollouts of each one's minimum
  int falls = 0;     // rollouts whose root went below fall_height_m (or that diverged)
  int diverged = 0;  // rollouts the engine flagged (non-finite or too fast): figures up to then
  double fall_height_m = 0.15;
};

// `rollouts` envs for `seconds` of control (env: physics and substeps; num_envs and the episode
// cap are set here); the controller (a LevelController with LatentChoice::PriorSample for the
// paper's table) drives them from seeded reference-state starts.
// recording: the first recording->clips rollouts as a trajectory (with a per-env root height
// channel).
SampleRolloutSummary sample_rollouts(
    const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
    rl::HumanoidEnvConfig env, rl::TrackingController& controller, int rollouts, double seconds,
    uint64_t seed, double control_dt = 1.0 / 30.0,
    const std::optional<rl::TrackingRecording>& recording = std::nullopt);

}  // namespace mpyr::pyramid
