// Reference switches: anchoring, pose matching and the next segment of a switching episode.
#include "rl/reference_switch.hpp"

#include <cmath>
#include <limits>

#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::rl {
namespace {

constexpr int kBodies = humanoid::kSmplJointCount;

// Heading (yaw) of a (w, x, y, z) root rotation: its x axis on the floor.
double heading_of(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return std::atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z));
}

constexpr int kFeatures = 6 * kBodies;

// Per body: the position relative to the root and kVelocityHorizon x the linear velocity, both in
// the root's heading frame (144 values). `stride` steps between coordinates.
void pose_features(const double* positions, const double* velocities, int stride,
                   const double* root_rotation, double* out) {
  const double yaw = heading_of(root_rotation), c = std::cos(yaw), s = std::sin(yaw);
  const double rx = positions[0], ry = positions[stride], rz = positions[2 * stride];
  const double h = ClipMatcher::kVelocityHorizon;
  for (int b = 0; b < kBodies; ++b) {
    const double x = positions[(3 * b) * stride] - rx, y = positions[(3 * b + 1) * stride] - ry;
    out[6 * b] = c * x + s * y;
    out[6 * b + 1] = c * y - s * x;
    out[6 * b + 2] = positions[(3 * b + 2) * stride] - rz;
    const double vx = velocities[(3 * b) * stride], vy = velocities[(3 * b + 1) * stride];
    out[6 * b + 3] = h * (c * vx + s * vy);
    out[6 * b + 4] = h * (c * vy - s * vx);
    out[6 * b + 5] = h * velocities[(3 * b + 2) * stride];
  }
}

void env_features(const humanoid::MotionFrameBatch& frames, int env, double* out) {
  const double q[4] = {
      frames.at(frames.body_rotation, 0, env), frames.at(frames.body_rotation, 1, env),
      frames.at(frames.body_rotation, 2, env), frames.at(frames.body_rotation, 3, env)};
  pose_features(&frames.body_position[static_cast<size_t>(env)],
                &frames.body_linear_velocity[static_cast<size_t>(env)], frames.stride, q, out);
}

}  // namespace

ClipMatcher::ClipMatcher(const humanoid::MotionLibrary& library) : library_(&library) {
  features_.resize(static_cast<size_t>(library.clip_count()));
  for (int c = 0; c < library.clip_count(); ++c) {
    const humanoid::MotionLibrary::Frames& fr = library.frames(c);
    const int frames = fr.clip.frame_count;
    std::vector<double>& out = features_[static_cast<size_t>(c)];
    out.resize(static_cast<size_t>(frames) * kFeatures);
    for (int f = 0; f < frames; ++f)
      pose_features(&fr.body_position[static_cast<size_t>(f) * kBodies * 3],
                    &fr.body_linear_velocity[static_cast<size_t>(f) * kBodies * 3], 1,
                    &fr.body_rotation[static_cast<size_t>(f) * kBodies * 4],
                    &out[static_cast<size_t>(f) * kFeatures]);
  }
}

double ClipMatcher::distance(int clip, int frame, const humanoid::MotionFrameBatch& frames,
                             int env) const {
  double pose[kFeatures];
  env_features(frames, env, pose);
  const double* f = &features_[static_cast<size_t>(clip)][static_cast<size_t>(frame) * kFeatures];
  double sum = 0.0;
  for (int k = 0; k < kFeatures; ++k) sum += (f[k] - pose[k]) * (f[k] - pose[k]);
  return sum;
}

ClipMatcher::Match ClipMatcher::closest(int clip, const humanoid::MotionFrameBatch& frames, int env,
                                        double tail) const {
  const humanoid::MotionClip& c = library_->clip(clip);
  const int count = c.frame_count;
  int last = count - 1;
  while (last > 0 && c.duration() - last / c.fps < tail) --last;
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int f = 0; f <= last; ++f) {
    const double d = distance(clip, f, frames, env);
    if (d < best_distance) best_distance = d, best = f;  // the first of equals
  }
  return {best / c.fps, std::sqrt(best_distance / kBodies)};
}

std::vector<FeasibleSwitch> feasible_switches(const ClipMatcher& matcher,
                                              const std::vector<int>& candidates,
                                              const humanoid::MotionFrameBatch& at_switch, int env,
                                              double tail, double max_rms) {
  std::vector<FeasibleSwitch> feasible;
  for (const int clip : candidates) {
    const ClipMatcher::Match match = matcher.closest(clip, at_switch, env, tail);
    if (match.rms <= max_rms) feasible.push_back({clip, match.time});
  }
  return feasible;
}

ReferenceSegment plan_switch(const humanoid::MotionLibrary& library, const FeasibleSwitch& landing,
                             int step, const humanoid::MotionFrameBatch& at_switch, int env) {
  const int clip = landing.clip;
  ReferenceSegment next;
  next.clip = clip;
  next.start_step = step;
  next.start_time = landing.time;
  // the new clip's root at that time, unanchored, against the reference's at the switch
  humanoid::MotionFrameBatch target;
  target.resize(1);
  const int clips[1] = {clip};
  const double times[1] = {next.start_time};
  library.sample(clips, times, target);
  const double q_old[4] = {
      at_switch.at(at_switch.body_rotation, 0, env), at_switch.at(at_switch.body_rotation, 1, env),
      at_switch.at(at_switch.body_rotation, 2, env), at_switch.at(at_switch.body_rotation, 3, env)};
  const double q_new[4] = {
      target.at(target.body_rotation, 0, 0), target.at(target.body_rotation, 1, 0),
      target.at(target.body_rotation, 2, 0), target.at(target.body_rotation, 3, 0)};
  const double yaw = heading_of(q_old) - heading_of(q_new), c = std::cos(yaw), s = std::sin(yaw);
  const double x = target.at(target.body_position, 0, 0), y = target.at(target.body_position, 1, 0);
  next.anchor.yaw = yaw;
  next.anchor.to_x = at_switch.at(at_switch.body_position, 0, env) - (c * x - s * y);
  next.anchor.to_y = at_switch.at(at_switch.body_position, 1, env) - (s * x + c * y);
  return next;
}

}  // namespace mpyr::rl
