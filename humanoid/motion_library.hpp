// The motion library: clips of a motion set with their derived per-frame quantities (world body
// frames through the engine's forward kinematics, finite-difference velocities) and batched
// queries over many environments at once: reference state at any time, weighted start sampling.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/aligned_vector.hpp"
#include "engine/model.hpp"
#include "humanoid/motion_clip.hpp"

namespace mpyr::humanoid {

// Reference state of num_envs environments, struct of arrays: element (coordinate c, env e) is at
// [c * stride + e]. Bodies are in SMPL joint order (0 = Pelvis); body coordinates are
// 3 * body + axis (4 * body + component for quaternions, w first). All world frame, SI units.
struct MotionFrameBatch {
  int num_envs = 0;
  // num_envs rounded up to 8, plus 8: with exactly num_envs, the rows of a batch of 512 envs lie
  // 4 KiB apart, so one env's coordinates all fall into the same L1 cache set and evict each other.
  int stride = 0;
  // Cache-line aligned, so that 8 envs from a multiple of 8 on are one line of a coordinate.
  using Field = engine::AlignedVector<double>;
  Field hinge_angle;            // 69 x stride, rad
  Field hinge_velocity;         // 69 x stride, rad/s
  Field body_position;          // 72 x stride, m
  Field body_rotation;          // 96 x stride, body frame in the world
  Field body_linear_velocity;   // 72 x stride, m/s (of each body origin)
  Field body_angular_velocity;  // 72 x stride, rad/s, world axes
  // Sets num_envs and zeroes every field.
  void resize(int envs);
  double& at(Field& field, int coord, int env) {
    return field[static_cast<std::size_t>(coord) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(env)];
  }
  double at(const Field& field, int coord, int env) const {
    return field[static_cast<std::size_t>(coord) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(env)];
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
  // The same into chosen envs of a batch: env envs[i] of out gets clip clips[i] at times[i]; the
  // other envs of out keep their values. Throws std::out_of_range for an env out does not have.
  // With Fields::root_and_hinges only what a reference state is made of is written (hinge angles
  // and velocities, the Pelvis's frame and velocities: all that set_reference_state reads).
  enum class Fields { all, root_and_hinges };
  void sample_into(std::span<const int> envs, std::span<const int> clips, std::span<const double> times, MotionFrameBatch& out,
                   Fields fields = Fields::all) const;

  // Start of episode `episode` of env `env`: a clip drawn with probability proportional to its
  // weight and a start time uniform in [0, duration), as pure functions of (seed, env, episode).
  void sample_starts(std::uint64_t seed, std::span<const int> envs, std::span<const std::uint64_t> episodes,
                     std::span<int> clip_out, std::span<double> time_out) const;
  // Clip weights for episode starts, checked once by start_weights(); `cumulative` holds their
  // running sums, one per clip.
  struct StartWeights {
    std::vector<double> cumulative;
  };
  // Other clip weights than the library's: one per clip, finite, >= 0, positive sum
  // (std::invalid_argument otherwise).
  StartWeights start_weights(std::span<const double> clip_weights) const;
  // The same draws with `weights` in place of the library's: they pick clips by these weights.
  void sample_starts(std::uint64_t seed, std::span<const int> envs, std::span<const std::uint64_t> episodes,
                     const StartWeights& weights, std::span<int> clip_out, std::span<double> time_out) const;

  // Per-frame derived data of one clip, frames x (24 x 3 | 24 x 4 | 69), for reports and tests.
  struct Frames {
    MotionClip clip;
    std::vector<double> body_position, body_rotation, body_linear_velocity, body_angular_velocity, hinge_velocity;
    // The great-circle arc from frame f to frame f + 1 of each body's rotation, so that sampling
    // needs one sin and cos per body: slerp(q_f, q_f+1, t) = cos(t angle) q_f + sin(t angle) u,
    // with `angle` half the rotation between the frames and u the unit quaternion orthogonal to
    // q_f toward q_f+1. frames x 24 (angle) and x 24 x 4 (u); zero for still arcs and the last frame.
    std::vector<double> arc_angle, arc_toward;
  };
  const Frames& frames(int index) const { return clips_[static_cast<std::size_t>(index)]; }

 private:
  std::vector<Frames> clips_;
  StartWeights clip_weights_;  // the clips' own weights
};

}  // namespace mpyr::humanoid
