// The motion library: clips of a motion set with their derived per-frame quantities (world body
// frames through the engine's forward kinematics, finite-difference velocities) and batched
// queries over many environments at once: reference state at any time, weighted start sampling.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_clip.hpp"

namespace mpyr::humanoid {

// Reference state of num_envs environments, struct of arrays: element (coordinate c, env e) is at
// [c * num_envs + e]. Bodies are in SMPL joint order (0 = Pelvis); body coordinates are
// 3 * body + axis (4 * body + component for quaternions, w first). All world frame, SI units.
struct MotionFrameBatch {
  int num_envs = 0;
  std::vector<double> hinge_angle;            // 69 x envs, rad
  std::vector<double> hinge_velocity;         // 69 x envs, rad/s
  std::vector<double> body_position;          // 72 x envs, m
  std::vector<double> body_rotation;          // 96 x envs, body frame in the world
  std::vector<double> body_linear_velocity;   // 72 x envs, m/s (of each body origin)
  std::vector<double> body_angular_velocity;  // 72 x envs, rad/s, world axes
  void resize(int envs);
  double& at(std::vector<double>& field, int coord, int env) {
    return field[static_cast<std::size_t>(coord) * static_cast<std::size_t>(num_envs) + static_cast<std::size_t>(env)];
  }
  double at(const std::vector<double>& field, int coord, int env) const {
    return field[static_cast<std::size_t>(coord) * static_cast<std::size_t>(num_envs) + static_cast<std::size_t>(env)];
  }
};

class MotionLibrary {
 public:
  // Derives every clip's body frames with the engine's forward_kinematics<double> of `model` (the
  // SMPL humanoid). Throws std::invalid_argument when a clip is empty or the model does not fit.
  MotionLibrary(MotionSet set, const engine::Model& model);

  int clip_count() const { return static_cast<int>(clips_.size()); }
  const MotionClip& clip(int index) const { return clips_[static_cast<std::size_t>(index)].clip; }
  double duration(int index) const { return clip(index).duration(); }

  // Reference of env e = clip clips[e] at time times[e] (s, clamped to [0, duration]): positions
  // and hinge angles lerped, rotations slerped, velocities lerped between the two nearest frames.
  void sample(std::span<const int> clips, std::span<const double> times, MotionFrameBatch& out) const;

  // Start of episode `episode` of env `env`: a clip drawn with probability proportional to its
  // weight and a start time uniform in [0, duration), as pure functions of (seed, env, episode).
  void sample_starts(std::uint64_t seed, std::span<const int> envs, std::span<const std::uint64_t> episodes,
                     std::span<int> clip_out, std::span<double> time_out) const;

  // Per-frame derived data of one clip, frames x (24 x 3 | 24 x 4 | 69), for reports and tests.
  struct Frames {
    MotionClip clip;
    std::vector<double> body_position, body_rotation, body_linear_velocity, body_angular_velocity, hinge_velocity;
  };
  const Frames& frames(int index) const { return clips_[static_cast<std::size_t>(index)]; }

 private:
  std::vector<Frames> clips_;
  std::vector<double> cumulative_weight_;
};

}  // namespace mpyr::humanoid
