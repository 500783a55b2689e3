// Scores of a probe rollout against two clips (the interpolation and composition probes,
// pyramid/latent_interpolation.hpp, latent_composition.hpp): every env starts on clip A's
// reference state at time 0 and clip B is re-anchored onto each env's start (its time-0 Pelvis
// put where A's is, facing the same way: humanoid/reference_anchor.hpp). After each control step
// add() records per env the body positions, and, until the env first diverges (a flagged lane the
// rollout restarts), the motion features and the body distances to A's and B's reference frames
// of the env's episode step.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "humanoid/reference_anchor.hpp"
#include "pyramid/motion_features.hpp"
#include "pyramid/probe_rollout.hpp"

namespace mpyr::pyramid {

// Clip `clip` re-anchored onto each env's current (start) state, [num_envs].
std::vector<humanoid::HorizontalAnchor> anchors_onto_envs(ProbeRollout& rollout, int clip);

// One recording label per env: "<name> <value>" (e.g. "alpha 0.25", "w 0.5").
std::vector<std::string> value_labels(const char* name, const std::vector<double>& values);

class TwoClipScores {
 public:
  TwoClipScores(int clip_a, int clip_b, std::vector<humanoid::HorizontalAnchor> anchors_b);

  const std::vector<humanoid::HorizontalAnchor>& anchors_b() const { return anchors_b_; }
  // The means of `encoder` (any level's) for clip A and for clip B (re-anchored) against envs'
  // states at their episode steps, each clip as one batch of those envs (as LevelController
  // batches them: a row's float rounding depends on the batch's size): means [2][envs.size(),
  // latent_dim], A's rows first.
  void encode(ClipEncoder& encoder, const ProbeRollout& rollout, std::span<const int> envs,
              int latent_dim, std::vector<float>& means);
  // After rollout.step(): the state reached, against the references of its time.
  void add(ProbeRollout& rollout, int step);

  MotionFeatures features(int env) const { return sums_[static_cast<size_t>(env)].mean(); }
  // m: mean over the valid steps (NaN for none)
  double distance_a(int env) const;
  double distance_b(int env) const;
  int diverged_at(int env) const { return diverged_at_[static_cast<size_t>(env)]; }  // 0: never
  // [steps][72] body positions after each control step
  const std::vector<std::vector<double>>& positions(int env) const {
    return positions_[static_cast<size_t>(env)];
  }

 private:
  int clip_a_, clip_b_;
  std::vector<humanoid::HorizontalAnchor> anchors_b_;
  std::vector<MotionFeatureSums> sums_;
  std::vector<double> distance_a_, distance_b_;
  std::vector<int> diverged_at_;
  std::vector<std::vector<std::vector<double>>> positions_;
  std::vector<ClipQuery> queries_, now_a_, now_b_;
  humanoid::MotionFrameBatch reference_a_, reference_b_;
};

}  // namespace mpyr::pyramid
