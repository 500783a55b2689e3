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
#include "engine/random.hpp"
#include "engine/tree_layout.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

namespace {

constexpr int kBodies = kSmplJointCount;

Quat load_quat(const double* q) { return {q[0], q[1], q[2], q[3]}; }

}  // namespace

void MotionFrameBatch::resize(int envs) {
  num_envs = envs;
  const auto n = static_cast<std::size_t>(envs);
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
    cumulative_weight_.push_back(total_weight);
    fr.clip = std::move(clip);
    clips_.push_back(std::move(fr));
  }
}

void MotionLibrary::sample(std::span<const int> clips, std::span<const double> times, MotionFrameBatch& out) const {
  if (clips.size() != times.size()) throw std::invalid_argument("MotionLibrary::sample: clips and times differ in size");
  const int n = static_cast<int>(clips.size());
  if (out.num_envs != n) out.resize(n);
  for (int e = 0; e < n; ++e) {
    const int c = clips[static_cast<std::size_t>(e)];
    if (c < 0 || c >= clip_count())
      throw std::out_of_range("MotionLibrary::sample: env " + std::to_string(e) + " asks for clip " + std::to_string(c) +
                              " of " + std::to_string(clip_count()));
    const Frames& fr = clips_[static_cast<std::size_t>(c)];
    const int frames = fr.clip.frame_count;
    const double at = std::clamp(times[static_cast<std::size_t>(e)] * fr.clip.fps, 0.0, static_cast<double>(frames - 1));
    const int i0 = std::min(static_cast<int>(at), frames - 1), i1 = std::min(i0 + 1, frames - 1);
    const double t = at - i0;
    const auto u0 = static_cast<std::size_t>(i0), u1 = static_cast<std::size_t>(i1);
    const auto lerp = [t](double a, double b) { return a + t * (b - a); };
    for (int h = 0; h < kHingeCount; ++h) {
      const auto uh = static_cast<std::size_t>(h);
      out.at(out.hinge_angle, h, e) = lerp(fr.clip.hinge_angle[u0 * kHingeCount + uh], fr.clip.hinge_angle[u1 * kHingeCount + uh]);
      out.at(out.hinge_velocity, h, e) = lerp(fr.hinge_velocity[u0 * kHingeCount + uh], fr.hinge_velocity[u1 * kHingeCount + uh]);
    }
    for (int b = 0; b < kBodies; ++b) {
      const auto ub = static_cast<std::size_t>(b);
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = ub * 3 + static_cast<std::size_t>(k);
        const std::size_t a0 = u0 * kBodies * 3 + i, a1 = u1 * kBodies * 3 + i;
        out.at(out.body_position, 3 * b + k, e) = lerp(fr.body_position[a0], fr.body_position[a1]);
        out.at(out.body_linear_velocity, 3 * b + k, e) = lerp(fr.body_linear_velocity[a0], fr.body_linear_velocity[a1]);
        out.at(out.body_angular_velocity, 3 * b + k, e) = lerp(fr.body_angular_velocity[a0], fr.body_angular_velocity[a1]);
      }
      const Quat q = quat_slerp(load_quat(&fr.body_rotation[(u0 * kBodies + ub) * 4]),
                                load_quat(&fr.body_rotation[(u1 * kBodies + ub) * 4]), t);
      for (int k = 0; k < 4; ++k) out.at(out.body_rotation, 4 * b + k, e) = q[static_cast<std::size_t>(k)];
    }
  }
}

void MotionLibrary::sample_starts(std::uint64_t seed, std::span<const int> envs, std::span<const std::uint64_t> episodes,
                                  std::span<int> clip_out, std::span<double> time_out) const {
  if (envs.size() != episodes.size() || clip_out.size() != envs.size() || time_out.size() != envs.size())
    throw std::invalid_argument("MotionLibrary::sample_starts: spans differ in size");
  if (clips_.empty()) throw std::invalid_argument("MotionLibrary::sample_starts: the library has no clips");
  for (std::size_t i = 0; i < envs.size(); ++i) {
    const auto env = static_cast<std::uint64_t>(envs[i]);
    const double u = engine::random_uniform(seed, env, episodes[i], 0) * cumulative_weight_.back();
    const auto it = std::upper_bound(cumulative_weight_.begin(), cumulative_weight_.end(), u);
    const int c = std::min(static_cast<int>(it - cumulative_weight_.begin()), clip_count() - 1);
    clip_out[i] = c;
    // random_uniform is never 1, so the start is strictly before the clip's end.
    time_out[i] = engine::random_uniform(seed, env, episodes[i], 1) * duration(c);
  }
}

}  // namespace mpyr::humanoid
