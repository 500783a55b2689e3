// Library construction and queries. Velocities are central differences of neighbouring frames
// (one-sided at the ends), angular ones from the relative rotation q[i+1] q[i-1]^-1, so they agree
// to second order with the motion the lerp/slerp sampling produces between frames.
#include "humanoid/motion_library.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/block_data.hpp"
#include "engine/kinematics.hpp"
#include "engine/lane.hpp"
#include "engine/random.hpp"
#include "engine/tree_layout.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

namespace {

constexpr int kBodies = kSmplJointCount;

Quat load_quat(const double* q) { return {q[0], q[1], q[2], q[3]}; }

// Frames::arc_angle and arc_toward from the body rotations (n frames).
void derive_rotation_arcs(MotionLibrary::Frames& fr, std::size_t n) {
  fr.arc_angle.assign(n * kBodies, 0.0);
  fr.arc_toward.assign(n * kBodies * 4, 0.0);
  for (std::size_t f = 0; f + 1 < n; ++f) {
    for (std::size_t b = 0; b < kBodies; ++b) {
      const Quat a = load_quat(&fr.body_rotation[(f * kBodies + b) * 4]);
      Quat next = load_quat(&fr.body_rotation[((f + 1) * kBodies + b) * 4]);
      // The short way round, as quat_slerp takes it.
      if (a[0] * next[0] + a[1] * next[1] + a[2] * next[2] + a[3] * next[3] < 0) next = {-next[0], -next[1], -next[2], -next[3]};
      const Quat rel = quat_multiply(quat_conjugate(a), next);
      const double s = std::sqrt(rel[1] * rel[1] + rel[2] * rel[2] + rel[3] * rel[3]);
      // Below this quat_slerp moves less than 1e-12 from q_f: a still arc.
      if (s < 1e-12) continue;
      fr.arc_angle[f * kBodies + b] = std::atan2(s, rel[0]);
      // a * (0, axis): the direction in which a slerp leaves a (unit, orthogonal to a).
      const Quat toward = quat_multiply(a, {0.0, rel[1] / s, rel[2] / s, rel[3] / s});
      for (std::size_t k = 0; k < 4; ++k) fr.arc_toward[(f * kBodies + b) * 4 + k] = toward[k];
    }
  }
}

// Where one env samples its clip: between frames f0 and f1 (= f0 + 1, or f0 at the end), t of the
// way from f0.
struct SamplePoint {
  const MotionLibrary::Frames* frames = nullptr;
  std::size_t f0 = 0, f1 = 0;
  double t = 0.0;
  int env = 0;
};

SamplePoint locate(const MotionLibrary::Frames& fr, double time, int env) {
  const int frames = fr.clip.frame_count;
  const double at = std::clamp(time * fr.clip.fps, 0.0, static_cast<double>(frames - 1));
  const int i0 = std::min(static_cast<int>(at), frames - 1), i1 = std::min(i0 + 1, frames - 1);
  return {&fr, static_cast<std::size_t>(i0), static_cast<std::size_t>(i1), at - i0, env};
}

// A sampled env's coordinates, the batch's fields one after another in this order. Sampling only
// the first `bodies` bodies (the root alone for a reference state) leaves the rest of each body
// field unwritten.
constexpr std::size_t kFieldWidths[] = {kHingeCount, kHingeCount, 3 * kBodies, 3 * kBodies, 3 * kBodies, 4 * kBodies};
constexpr std::size_t kSampleWidth = 2 * kHingeCount + 13 * kBodies;

std::size_t field_count(std::size_t field, std::size_t bodies) { return field < 2 ? kHingeCount : kFieldWidths[field] / kBodies * bodies; }

MotionFrameBatch::Field* batch_field(MotionFrameBatch& out, std::size_t field) {
  MotionFrameBatch::Field* fields[] = {&out.hinge_angle,          &out.hinge_velocity,        &out.body_position,
                                       &out.body_linear_velocity, &out.body_angular_velocity, &out.body_rotation};
  return fields[field];
}

// Lerps the first `count` of the `width` per-frame coordinates of `frames` into v.
double* lerp(const SamplePoint& p, const std::vector<double>& frames, std::size_t width, std::size_t count, double* v) {
  const double* from = &frames[p.f0 * width];
  const double* to = &frames[p.f1 * width];
  for (std::size_t c = 0; c < count; ++c) v[c] = from[c] + p.t * (to[c] - from[c]);
  return v + width;
}

// quat_slerp(q_f0, q_f1, t) of the first `bodies` bodies along their arcs; unit up to rounding, as
// cos and sin weigh two orthonormal quaternions.
void slerp(const SamplePoint& p, std::size_t bodies, double* v) {
  const MotionLibrary::Frames& fr = *p.frames;
  const double* from = &fr.body_rotation[p.f0 * kBodies * 4];
  const double* toward = &fr.arc_toward[p.f0 * kBodies * 4];
  // sin and cos of 8 bodies at a time (the simd versions agree with std::sin and cos to an ulp).
  using Pack = engine::stdx::fixed_size_simd<double, 8>;
  static_assert(kBodies % Pack::size() == 0);
  double cos_t[kBodies], sin_t[kBodies];
  for (std::size_t b = 0; b < bodies; b += Pack::size()) {
    const Pack angle = Pack(p.t) * Pack(&fr.arc_angle[p.f0 * kBodies + b], engine::stdx::element_aligned);
    engine::stdx::cos(angle).copy_to(cos_t + b, engine::stdx::element_aligned);
    engine::stdx::sin(angle).copy_to(sin_t + b, engine::stdx::element_aligned);
  }
  for (std::size_t b = 0; b < bodies; ++b) {
    for (std::size_t k = 4 * b; k < 4 * b + 4; ++k) v[k] = cos_t[b] * from[k] + sin_t[b] * toward[k];
  }
}

void sample_point(const SamplePoint& p, std::size_t bodies, double* v) {
  const MotionLibrary::Frames& fr = *p.frames;
  v = lerp(p, fr.clip.hinge_angle, kHingeCount, kHingeCount, v);
  v = lerp(p, fr.hinge_velocity, kHingeCount, kHingeCount, v);
  v = lerp(p, fr.body_position, 3 * kBodies, 3 * bodies, v);
  v = lerp(p, fr.body_linear_velocity, 3 * kBodies, 3 * bodies, v);
  v = lerp(p, fr.body_angular_velocity, 3 * kBodies, 3 * bodies, v);
  slerp(p, bodies, v);
}

// Envs are sampled in blocks of 8 and written to the batch coordinate by coordinate: 8 consecutive
// envs share a cache line of each coordinate, which written env by env would be visited 8 times
// with some 450 other lines in between (measured 1.4x slower).
constexpr std::size_t kBlock = 8;

void store_block(std::span<const SamplePoint> points, std::size_t bodies, const double (*values)[kSampleWidth], MotionFrameBatch& out) {
  std::size_t offset = 0;
  for (std::size_t f = 0; f < std::size(kFieldWidths); offset += kFieldWidths[f], ++f) {
    MotionFrameBatch::Field& field = *batch_field(out, f);
    for (std::size_t c = 0; c < field_count(f, bodies); ++c) {
      double* row = &out.at(field, static_cast<int>(c), 0);
      for (std::size_t i = 0; i < points.size(); ++i) row[points[i].env] = values[i][offset + c];
    }
  }
}

}  // namespace

void MotionFrameBatch::resize(int envs) {
  num_envs = envs;
  stride = (envs + 7) / 8 * 8 + 8;
  const auto n = static_cast<std::size_t>(stride);
  hinge_angle.assign(kHingeCount * n, 0.0);
  hinge_velocity.assign(kHingeCount * n, 0.0);
  body_position.assign(3 * kBodies * n, 0.0);
  body_rotation.assign(4 * kBodies * n, 0.0);
  body_linear_velocity.assign(3 * kBodies * n, 0.0);
  body_angular_velocity.assign(3 * kBodies * n, 0.0);
}

MotionLibrary::MotionLibrary(MotionSet set, const engine::Model& model) {
  const HingeLayout hinges = HingeLayout::build(model);
  const engine::TreeLayout tree = engine::TreeLayout::build(model);
  engine::Kinematics<double> kin;
  kin.resize(model);
  double total_weight = 0.0;
  for (MotionClip& clip : set.clips) {
    const int n = clip.frame_count;
    if (n < 1 || clip.root_position.size() != 3u * static_cast<std::size_t>(n) ||
        clip.root_rotation.size() != 4u * static_cast<std::size_t>(n) ||
        clip.hinge_angle.size() != static_cast<std::size_t>(kHingeCount) * static_cast<std::size_t>(n) || !(clip.fps > 0) ||
        !(clip.weight > 0))
      throw std::invalid_argument("MotionLibrary: clip '" + clip.name + "' is empty or inconsistent");
    Frames fr;
    const auto un = static_cast<std::size_t>(n);
    fr.body_position.resize(un * kBodies * 3);
    fr.body_rotation.resize(un * kBodies * 4);
    fr.body_linear_velocity.resize(un * kBodies * 3);
    fr.body_angular_velocity.resize(un * kBodies * 3);
    fr.hinge_velocity.resize(un * kHingeCount);
    std::vector<double> qpos = model.qpos0;
    for (std::size_t f = 0; f < un; ++f) {
      for (int k = 0; k < 3; ++k) qpos[static_cast<std::size_t>(hinges.root_qpos + k)] = clip.root_position[3 * f + static_cast<std::size_t>(k)];
      for (int k = 0; k < 4; ++k) qpos[static_cast<std::size_t>(hinges.root_qpos + 3 + k)] = clip.root_rotation[4 * f + static_cast<std::size_t>(k)];
      for (std::size_t h = 0; h < kHingeCount; ++h)
        qpos[static_cast<std::size_t>(hinges.qpos[h])] = clip.hinge_angle[f * kHingeCount + h] + model.qpos0[static_cast<std::size_t>(hinges.qpos[h])];
      engine::forward_kinematics(model, tree, qpos.data(), kin);
      for (std::size_t b = 0; b < kBodies; ++b) {
        const auto mb = static_cast<std::size_t>(hinges.body[b]);
        const auto& p = kin.body_pos[mb];
        const auto& q = kin.body_quat[mb];
        double* pos = &fr.body_position[(f * kBodies + b) * 3];
        double* rot = &fr.body_rotation[(f * kBodies + b) * 4];
        pos[0] = p.x, pos[1] = p.y, pos[2] = p.z;
        Quat qb = quat_normalized({q.w, q.x, q.y, q.z});
        if (f > 0) {
          // Sign continuity, so neighbouring frames interpolate along the short arc.
          const double* prev = rot - kBodies * 4;
          if (prev[0] * qb[0] + prev[1] * qb[1] + prev[2] * qb[2] + prev[3] * qb[3] < 0) qb = {-qb[0], -qb[1], -qb[2], -qb[3]};
        }
        for (int k = 0; k < 4; ++k) rot[k] = qb[static_cast<std::size_t>(k)];
      }
    }
    for (std::size_t f = 0; f < un; ++f) {
      const std::size_t f0 = f == 0 ? 0 : f - 1, f1 = std::min(f + 1, un - 1);
      const double dt = f1 > f0 ? static_cast<double>(f1 - f0) / clip.fps : 1.0;
      const double scale = f1 > f0 ? 1.0 / dt : 0.0;  // a one-frame clip stands still
      for (std::size_t b = 0; b < kBodies; ++b) {
        for (std::size_t k = 0; k < 3; ++k)
          fr.body_linear_velocity[(f * kBodies + b) * 3 + k] =
              scale * (fr.body_position[(f1 * kBodies + b) * 3 + k] - fr.body_position[(f0 * kBodies + b) * 3 + k]);
        const Quat q0 = load_quat(&fr.body_rotation[(f0 * kBodies + b) * 4]);
        const Quat q1 = load_quat(&fr.body_rotation[(f1 * kBodies + b) * 4]);
        const Vec3 w = quat_to_rotation_vector(quat_multiply(q1, quat_conjugate(q0)));
        for (std::size_t k = 0; k < 3; ++k) fr.body_angular_velocity[(f * kBodies + b) * 3 + k] = scale * w[k];
      }
      for (std::size_t h = 0; h < kHingeCount; ++h)
        fr.hinge_velocity[f * kHingeCount + h] = scale * (clip.hinge_angle[f1 * kHingeCount + h] - clip.hinge_angle[f0 * kHingeCount + h]);
    }
    total_weight += clip.weight;
    clip_weights_.cumulative.push_back(total_weight);
    derive_rotation_arcs(fr, un);
    fr.clip = std::move(clip);
    clips_.push_back(std::move(fr));
  }
}

void MotionLibrary::sample(std::span<const int> clips, std::span<const double> times, MotionFrameBatch& out) const {
  if (clips.size() != times.size()) throw std::invalid_argument("MotionLibrary::sample: clips and times differ in size");
  const int n = static_cast<int>(clips.size());
  if (out.num_envs != n) out.resize(n);
  std::vector<int> envs(clips.size());
  for (int e = 0; e < n; ++e) envs[static_cast<std::size_t>(e)] = e;
  sample_into(envs, clips, times, out);
}

void MotionLibrary::sample_into(std::span<const int> envs, std::span<const int> clips, std::span<const double> times,
                                MotionFrameBatch& out, Fields fields) const {
  const std::size_t bodies = fields == Fields::all ? kBodies : 1;
  if (clips.size() != envs.size() || times.size() != envs.size())
    throw std::invalid_argument("MotionLibrary::sample_into: envs, clips and times differ in size");
  for (std::size_t first = 0; first < envs.size(); first += kBlock) {
    const std::size_t count = std::min(kBlock, envs.size() - first);
    SamplePoint points[kBlock];
    double values[kBlock][kSampleWidth];
    for (std::size_t i = 0; i < count; ++i) {
      const int e = envs[first + i], c = clips[first + i];
      if (c < 0 || c >= clip_count())
        throw std::out_of_range("MotionLibrary::sample: env " + std::to_string(e) + " asks for clip " + std::to_string(c) + " of " +
                                std::to_string(clip_count()));
      if (e < 0 || e >= out.num_envs)
        throw std::out_of_range("MotionLibrary::sample: env " + std::to_string(e) + " of a batch of " + std::to_string(out.num_envs));
      points[i] = locate(clips_[static_cast<std::size_t>(c)], times[first + i], e);
      sample_point(points[i], bodies, values[i]);
    }
    store_block(std::span<const SamplePoint>(points, count), bodies, values, out);
  }
}

void MotionLibrary::sample_starts(std::uint64_t seed, std::span<const int> envs, std::span<const std::uint64_t> episodes,
                                  std::span<int> clip_out, std::span<double> time_out) const {
  sample_starts(seed, envs, episodes, clip_weights_, clip_out, time_out);
}

MotionLibrary::StartWeights MotionLibrary::start_weights(std::span<const double> clip_weights) const {
  if (clip_weights.size() != clips_.size())
    throw std::invalid_argument("MotionLibrary::start_weights: " + std::to_string(clip_weights.size()) +
                                " clip weights for " + std::to_string(clips_.size()) + " clips");
  StartWeights weights;
  double total = 0.0;
  for (const double w : clip_weights) {
    if (!(w >= 0.0 && std::isfinite(w)))
      throw std::invalid_argument("MotionLibrary::start_weights: clip weight " + std::to_string(w) + " is not finite and >= 0");
    total += w;
    weights.cumulative.push_back(total);
  }
  if (!(total > 0.0)) throw std::invalid_argument("MotionLibrary::start_weights: clip weights sum to 0");
  return weights;
}

void MotionLibrary::sample_starts(std::uint64_t seed, std::span<const int> envs, std::span<const std::uint64_t> episodes,
                                  const StartWeights& weights, std::span<int> clip_out, std::span<double> time_out) const {
  const std::vector<double>& cumulative_weight = weights.cumulative;
  if (cumulative_weight.size() != clips_.size())
    throw std::invalid_argument("MotionLibrary::sample_starts: weights of " + std::to_string(cumulative_weight.size()) +
                                " clips for a library of " + std::to_string(clips_.size()));
  if (envs.size() != episodes.size() || clip_out.size() != envs.size() || time_out.size() != envs.size())
    throw std::invalid_argument("MotionLibrary::sample_starts: spans differ in size");
  if (clips_.empty()) throw std::invalid_argument("MotionLibrary::sample_starts: the library has no clips");
  for (std::size_t i = 0; i < envs.size(); ++i) {
    const auto env = static_cast<std::uint64_t>(envs[i]);
    const double u = engine::random_uniform(seed, env, episodes[i], 0) * cumulative_weight.back();
    // a clip of weight 0 owns an empty interval and is never drawn
    const auto it = std::upper_bound(cumulative_weight.begin(), cumulative_weight.end(), u);
    const int c = std::min(static_cast<int>(it - cumulative_weight.begin()), clip_count() - 1);
    clip_out[i] = c;
    // random_uniform is never 1, so the start is strictly before the clip's end.
    time_out[i] = engine::random_uniform(seed, env, episodes[i], 1) * duration(c);
  }
}

}  // namespace mpyr::humanoid
