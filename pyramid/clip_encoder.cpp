// ClipEncoder: the queried envs' bodies and clip frames side by side, their reference
// observations as the goal, the encoder's mean.
#include "pyramid/clip_encoder.hpp"

#include <cstring>
#include <numeric>

#include "humanoid/tracking.hpp"

namespace mpyr::pyramid {
namespace {

// Entry i of out = env queries[i].env of in, every field.
void gather_envs(const humanoid::MotionFrameBatch& in, std::span<const ClipQuery> queries,
                 humanoid::MotionFrameBatch& out) {
  const int n = static_cast<int>(queries.size());
  if (out.num_envs != n) out.resize(n);
  const auto copy = [&](const humanoid::MotionFrameBatch::Field& from,
                        humanoid::MotionFrameBatch::Field& to, int coords) {
    for (int c = 0; c < coords; ++c)
      for (int i = 0; i < n; ++i)
        out.at(to, c, i) = in.at(from, c, queries[static_cast<size_t>(i)].env);
  };
  copy(in.hinge_angle, out.hinge_angle, 69);
  copy(in.hinge_velocity, out.hinge_velocity, 69);
  copy(in.body_position, out.body_position, 72);
  copy(in.body_rotation, out.body_rotation, 96);
  copy(in.body_linear_velocity, out.body_linear_velocity, 72);
  copy(in.body_angular_velocity, out.body_angular_velocity, 72);
}

}  // namespace

ClipEncoder::ClipEncoder(std::shared_ptr<const humanoid::MotionLibrary> motions, LatentLevel& level,
                         double control_dt)
    : motions_(std::move(motions)), level_(level), control_dt_(control_dt) {}

void ClipEncoder::reference(std::span<const ClipQuery> queries, int offset,
                            humanoid::MotionFrameBatch& out) {
  const int n = static_cast<int>(queries.size());
  if (out.num_envs < n) out.resize(n);
  std::vector<int> entries(static_cast<size_t>(n)), clips(static_cast<size_t>(n));
  std::vector<double> times(static_cast<size_t>(n));
  std::iota(entries.begin(), entries.end(), 0);
  for (int i = 0; i < n; ++i) {
    const ClipQuery& q = queries[static_cast<size_t>(i)];
    clips[static_cast<size_t>(i)] = q.clip;
    // as rl::TrackingTask::time_of: start time (0) + control steps x control_dt
    times[static_cast<size_t>(i)] = 0.0 + (q.step + offset) * control_dt_;
  }
  motions_->sample_into(entries, clips, times, out);
  for (int i = 0; i < n; ++i)
    if (queries[static_cast<size_t>(i)].anchor)
      humanoid::apply_anchor(*queries[static_cast<size_t>(i)].anchor, out, i);
}

void ClipEncoder::encode(const humanoid::MotionFrameBatch& bodies, const float* observations,
                         int obs_width, std::span<const ClipQuery> queries, float* means) {
  const LevelSpec& spec = level_.spec();
  const int n = static_cast<int>(queries.size());
  if (n == 0) return;
  if (inputs_.rows() < n) {
    inputs_ = nn::Tensor<float>(n, spec.encoder_input());
    mean_ = nn::Tensor<float>(n, spec.latent_dim);
    log_std_ = nn::Tensor<float>(n, spec.latent_dim);
  }
  gather_envs(bodies, queries, simulated_);
  if (reference_.num_envs != n) reference_.resize(n);
  rows_.resize(static_cast<size_t>(n) * kReferenceColumns);
  for (int i = 0; i < n; ++i)
    std::memcpy(inputs_.row(i),
                observations + static_cast<size_t>(queries[static_cast<size_t>(i)].env) * obs_width,
                sizeof(float) * spec.proprio_dim);
  for (size_t k = 0; k < spec.goal_offsets.size(); ++k) {
    reference(queries, spec.goal_offsets[k], reference_);
    humanoid::reference_observation(simulated_, reference_, rows_);
    for (int i = 0; i < n; ++i)
      std::memcpy(inputs_.row(i) + spec.proprio_dim + k * kReferenceColumns,
                  rows_.data() + static_cast<size_t>(i) * kReferenceColumns,
                  sizeof(float) * kReferenceColumns);
  }
  level_.normalizer().normalize(inputs_.data(), inputs_.data(), n);
  const float* heads = level_.encoder().infer(inputs_.data(), n);
  split_gaussian_head(spec, heads, n, mean_.data(), log_std_.data());
  std::memcpy(means, mean_.data(), sizeof(float) * static_cast<size_t>(n) * spec.latent_dim);
}

}  // namespace mpyr::pyramid
