// TwoClipScores: per-env features and distances to two references until the env diverges.
#include "pyramid/two_clip_scores.hpp"

#include <cstdio>
#include <limits>

namespace mpyr::pyramid {

std::vector<humanoid::HorizontalAnchor> anchors_onto_envs(ProbeRollout& rollout, int clip) {
  const int n = rollout.num_envs();
  std::vector<ClipQuery> starts(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) starts[static_cast<size_t>(e)] = {e, clip, 0, std::nullopt};
  humanoid::MotionFrameBatch start;
  rollout.encoder().reference(starts, 0, start);
  std::vector<humanoid::HorizontalAnchor> anchors(static_cast<size_t>(n));
  for (int e = 0; e < n; ++e)
    anchors[static_cast<size_t>(e)] = humanoid::anchor_onto(start, e, rollout.bodies(), e);
  return anchors;
}

TwoClipScores::TwoClipScores(int clip_a, int clip_b,
                             std::vector<humanoid::HorizontalAnchor> anchors_b)
    : clip_a_(clip_a), clip_b_(clip_b), anchors_b_(std::move(anchors_b)) {
  const size_t n = anchors_b_.size();
  sums_.resize(n);
  distance_a_.assign(n, 0.0);
  distance_b_.assign(n, 0.0);
  diverged_at_.assign(n, 0);
  positions_.resize(n);
}

void TwoClipScores::encode(ClipEncoder& encoder, const ProbeRollout& rollout,
                           std::span<const int> envs, int latent_dim, std::vector<float>& means) {
  const size_t rows = envs.size();
  if (rows == 0) return;
  means.resize(2 * rows * static_cast<size_t>(latent_dim));
  for (int side = 0; side < 2; ++side) {
    queries_.clear();
    for (const int e : envs)
      queries_.push_back(side == 0 ? ClipQuery{e, clip_a_, rollout.episode_step(e), std::nullopt}
                                   : ClipQuery{e, clip_b_, rollout.episode_step(e),
                                               anchors_b_[static_cast<size_t>(e)]});
    encoder.encode(rollout.bodies(), rollout.observations(), rollout.obs_width(), queries_,
                   means.data() + side * rows * latent_dim);
  }
}

void TwoClipScores::add(ProbeRollout& rollout, int step) {
  const int n = rollout.num_envs();
  now_a_.clear();
  now_b_.clear();
  for (int e = 0; e < n; ++e) {
    now_a_.push_back({e, clip_a_, rollout.episode_step(e), std::nullopt});
    now_b_.push_back({e, clip_b_, rollout.episode_step(e), anchors_b_[static_cast<size_t>(e)]});
  }
  rollout.encoder().reference(now_a_, 0, reference_a_);
  rollout.encoder().reference(now_b_, 0, reference_b_);
  const humanoid::MotionFrameBatch& bodies = rollout.bodies();
  for (int e = 0; e < n; ++e) {
    const auto s = static_cast<size_t>(e);
    std::vector<double> p(72);
    for (int c = 0; c < 72; ++c) p[static_cast<size_t>(c)] = bodies.at(bodies.body_position, c, e);
    positions_[s].push_back(std::move(p));
    if (rollout.diverged(e)) {  // the figures stop at the last valid state
      if (diverged_at_[s] == 0) diverged_at_[s] = step;
      continue;
    }
    sums_[s].add(bodies, e);
    distance_a_[s] += mean_body_distance(bodies, e, reference_a_, e);
    distance_b_[s] += mean_body_distance(bodies, e, reference_b_, e);
  }
}

double TwoClipScores::distance_a(int env) const {
  const int valid = features(env).steps;
  return valid ? distance_a_[static_cast<size_t>(env)] / valid
               : std::numeric_limits<double>::quiet_NaN();
}

double TwoClipScores::distance_b(int env) const {
  const int valid = features(env).steps;
  return valid ? distance_b_[static_cast<size_t>(env)] / valid
               : std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> value_labels(const char* name, const std::vector<double>& values) {
  std::vector<std::string> labels;
  char text[64];
  for (const double value : values) {
    std::snprintf(text, sizeof(text), "%s %.3g", name, value);
    labels.push_back(text);
  }
  return labels;
}

}  // namespace mpyr::pyramid
