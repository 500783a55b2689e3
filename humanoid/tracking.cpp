// Tracking terms. The heading frame is the root's yaw: the angle of the Pelvis x axis projected on
// the floor (x is level at rest; the Pelvis's y axis points up the spine). Quantities are turned by
// the inverse heading only, so pitch and roll of the root stay observable.
#include "humanoid/tracking.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mpyr::humanoid {

namespace {

constexpr int kBodies = kSmplJointCount;

struct Frame {
  const MotionFrameBatch& batch;
  int env;
  Vec3 position(int b) const { return {get(batch.body_position, 3 * b), get(batch.body_position, 3 * b + 1), get(batch.body_position, 3 * b + 2)}; }
  Vec3 linear(int b) const {
    return {get(batch.body_linear_velocity, 3 * b), get(batch.body_linear_velocity, 3 * b + 1), get(batch.body_linear_velocity, 3 * b + 2)};
  }
  Vec3 angular(int b) const {
    return {get(batch.body_angular_velocity, 3 * b), get(batch.body_angular_velocity, 3 * b + 1), get(batch.body_angular_velocity, 3 * b + 2)};
  }
  Quat rotation(int b) const {
    return quat_normalized({get(batch.body_rotation, 4 * b), get(batch.body_rotation, 4 * b + 1), get(batch.body_rotation, 4 * b + 2),
                            get(batch.body_rotation, 4 * b + 3)});
  }
  double get(const std::vector<double>& field, int coord) const { return batch.at(field, coord, env); }
};

// Inverse heading rotation Rz(-yaw) of the root of `f`.
Quat inverse_heading(const Frame& f) {
  const Vec3 x_axis = quat_rotate(f.rotation(0), {1, 0, 0});
  return quat_from_axis_rotation(2, -std::atan2(x_axis[1], x_axis[0]));
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm2(const Vec3& a) { return a[0] * a[0] + a[1] * a[1] + a[2] * a[2]; }

float* put3(float* out, const Vec3& v) {
  for (std::size_t k = 0; k < 3; ++k) *out++ = static_cast<float>(v[k]);
  return out;
}
// 6D rotation (PHC's tangent-normal): the rotated x axis, then the rotated z axis.
float* put6(float* out, const Quat& q) {
  out = put3(out, quat_rotate(q, {1, 0, 0}));
  return put3(out, quat_rotate(q, {0, 0, 1}));
}

void check(const MotionFrameBatch& a, std::span<float> out, int width, const char* what) {
  if (out.size() != static_cast<std::size_t>(a.num_envs) * static_cast<std::size_t>(width))
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(a.num_envs) + " x " + std::to_string(width) +
                                " outputs, found " + std::to_string(out.size()));
}

}  // namespace

void proprioception(const MotionFrameBatch& humanoid, std::span<float> out) {
  check(humanoid, out, kProprioceptionSize, "proprioception");
  for (int e = 0; e < humanoid.num_envs; ++e) {
    const Frame f{humanoid, e};
    const Quat heading = inverse_heading(f);
    const Vec3 root = f.position(0);
    float* o = out.data() + static_cast<std::size_t>(e) * kProprioceptionSize;
    *o++ = static_cast<float>(root[2]);
    for (int b = 1; b < kBodies; ++b) o = put3(o, quat_rotate(heading, sub(f.position(b), root)));
    for (int b = 0; b < kBodies; ++b) o = put6(o, quat_multiply(heading, f.rotation(b)));
    for (int b = 0; b < kBodies; ++b) o = put3(o, quat_rotate(heading, f.linear(b)));
    for (int b = 0; b < kBodies; ++b) o = put3(o, quat_rotate(heading, f.angular(b)));
  }
}

void reference_observation(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, std::span<float> out) {
  check(humanoid, out, kReferenceObservationSize, "reference_observation");
  if (reference.num_envs != humanoid.num_envs) throw std::invalid_argument("reference_observation: batches differ in size");
  for (int e = 0; e < humanoid.num_envs; ++e) {
    const Frame f{humanoid, e}, r{reference, e};
    const Quat heading = inverse_heading(f);
    const Quat heading_back = quat_conjugate(heading);
    const Vec3 root = f.position(0);
    float* o = out.data() + static_cast<std::size_t>(e) * kReferenceObservationSize;
    for (int b = 0; b < kBodies; ++b) o = put3(o, quat_rotate(heading, sub(r.position(b), f.position(b))));
    // Rotation difference ref * sim^-1 (world), conjugated into the heading frame.
    for (int b = 0; b < kBodies; ++b)
      o = put6(o, quat_multiply(quat_multiply(heading, quat_multiply(r.rotation(b), quat_conjugate(f.rotation(b)))), heading_back));
    for (int b = 0; b < kBodies; ++b) o = put3(o, quat_rotate(heading, sub(r.linear(b), f.linear(b))));
    for (int b = 0; b < kBodies; ++b) o = put3(o, quat_rotate(heading, sub(r.angular(b), f.angular(b))));
    for (int b = 0; b < kBodies; ++b) o = put3(o, quat_rotate(heading, sub(r.position(b), root)));
    for (int b = 0; b < kBodies; ++b) o = put6(o, quat_multiply(heading, r.rotation(b)));
  }
}

void tracking_reward(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, std::span<float> reward,
                     std::span<std::uint8_t> terminated, const TrackingRewardConfig& c) {
  const auto n = static_cast<std::size_t>(humanoid.num_envs);
  if (reference.num_envs != humanoid.num_envs || reward.size() != n || terminated.size() != n)
    throw std::invalid_argument("tracking_reward: batches and outputs differ in size");
  for (int e = 0; e < humanoid.num_envs; ++e) {
    const Frame f{humanoid, e}, r{reference, e};
    double e_pos = 0, e_rot = 0, e_vel = 0, e_ang = 0, worst = 0;
    for (int b = 0; b < kBodies; ++b) {
      const double d2 = norm2(sub(r.position(b), f.position(b)));
      e_pos += d2;
      worst = std::max(worst, d2);
      const double angle = quat_angle_between(r.rotation(b), f.rotation(b));
      e_rot += angle * angle;
      e_vel += norm2(sub(r.linear(b), f.linear(b)));
      e_ang += norm2(sub(r.angular(b), f.angular(b)));
    }
    e_pos /= kBodies, e_rot /= kBodies, e_vel /= kBodies, e_ang /= kBodies;
    const auto ue = static_cast<std::size_t>(e);
    reward[ue] = static_cast<float>(c.weight_position * std::exp(-c.scale_position * e_pos) +
                                    c.weight_rotation * std::exp(-c.scale_rotation * e_rot) +
                                    c.weight_velocity * std::exp(-c.scale_velocity * e_vel) +
                                    c.weight_angular_velocity * std::exp(-c.scale_angular_velocity * e_ang));
    terminated[ue] = worst > c.termination_distance * c.termination_distance ? 1 : 0;
  }
}

}  // namespace mpyr::humanoid
