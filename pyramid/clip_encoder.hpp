// A level's tracking latent for any clip: the mean of the encoder q_l(z | s^p, goal), as the
// tracking latent controller chooses it (LevelController, LatentChoice::EncoderMean), but for a
// clip, a clip time and a re-anchoring of the clip (humanoid/reference_anchor.hpp) given per row
// instead of the env's own. The goal is the reference observations (576 each) of the clip's
// frames at the level's goal offsets against the simulated bodies of the row's env. Where clip,
// time and anchor are the env's own (its TrackingTask clip from time 0, no anchor), each row is
// the same floats as LevelController's for the same rows in one call (a row's fp32 rounding
// depends on the size of its batch; tests/pyramid/latent_interpolation_test.cpp).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "humanoid/motion_library.hpp"
#include "humanoid/reference_anchor.hpp"
#include "nn/tensor.hpp"
#include "pyramid/latent_level.hpp"

namespace mpyr::pyramid {

struct ClipQuery {
  int env = 0;   // row of the simulated bodies and of the observations
  int clip = 0;  // motion-library clip
  int step = 0;  // control steps since the clip's time 0: goal k is the frame at step + offsets[k]
  std::optional<humanoid::HorizontalAnchor> anchor;  // none: the clip where it was captured
};

class ClipEncoder {
 public:
  // control_dt: the tracking task's (rl::TrackingTaskConfig::control_dt), so that reference times
  // are the task's to the bit.
  ClipEncoder(std::shared_ptr<const humanoid::MotionLibrary> motions, LatentLevel& level,
              double control_dt);

  // means [queries.size(), latent_dim]: bodies are the simulated envs (body_state_from_engine),
  // observations their tracking observations (s^p in the first proprio_dim of obs_width columns).
  void encode(const humanoid::MotionFrameBatch& bodies, const float* observations, int obs_width,
              std::span<const ClipQuery> queries, float* means);
  // The (anchored) reference frames of the queries at step + offset into entries 0.. of out.
  void reference(std::span<const ClipQuery> queries, int offset, humanoid::MotionFrameBatch& out);

 private:
  std::shared_ptr<const humanoid::MotionLibrary> motions_;
  LatentLevel& level_;
  double control_dt_;
  humanoid::MotionFrameBatch simulated_, reference_;
  std::vector<float> rows_;
  nn::Tensor<float> inputs_, mean_, log_std_;
};

}  // namespace mpyr::pyramid
