// Tracking terms. The heading frame is the root's yaw: the angle of the Pelvis x axis projected on
// the floor (x is level at rest; the Pelvis's y axis points up the spine). Quantities are turned by
// the inverse heading only, so pitch and roll of the root stay observable.
//
// Every term is computed for 8 envs at once, one per lane of a double simd: a batch keeps one
// coordinate of consecutive envs side by side, so a single load fetches it for all 8. The small
// lane helpers are forced inline (MPYR_LANE_INLINE, as in the engine): out of line, every simd
// argument and result would go through memory.
#include "humanoid/tracking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/lane.hpp"

namespace mpyr::humanoid {

namespace {

namespace stdx = engine::stdx;

constexpr int kBodies = kSmplJointCount;
using Lanes = stdx::fixed_size_simd<double, 8>;
using FloatLanes = stdx::fixed_size_simd<float, 8>;
constexpr int kLanes = static_cast<int>(Lanes::size());
using LaneVec = std::array<Lanes, 3>;

// Up to 8 envs of a batch: lane l is env env[l], for l < count.
struct EnvGroup {
  int env[kLanes] = {};
  int count = 0;
  bool consecutive = false;  // env[l] = env[0] + l: one load per coordinate
};

// Calls fn(group) for the envs with mask[e] != 0 (every env when mask is null), 8 at a time.
template <class Fn>
void for_each_group(int num_envs, const std::uint8_t* mask, Fn fn) {
  EnvGroup g;
  const auto flush = [&] {
    g.consecutive = g.env[g.count - 1] == g.env[0] + g.count - 1;
    fn(const_cast<const EnvGroup&>(g));
    g.count = 0;
  };
  for (int e = 0; e < num_envs; ++e) {
    if (mask && !mask[e]) continue;
    g.env[g.count++] = e;
    if (g.count == kLanes) flush();
  }
  if (g.count > 0) flush();
}

// One group's view of a batch. Lanes past the group's envs hold whatever the batch has there (its
// padding or other envs, both finite) and are never written out.
struct Frame {
  const MotionFrameBatch& batch;
  const EnvGroup& group;
  MPYR_LANE_INLINE Lanes get(const MotionFrameBatch::Field& field, int coord) const {
    const double* row = field.data() + static_cast<std::size_t>(coord) * static_cast<std::size_t>(batch.stride);
    // The batch's rows are padded by 8, so a full load from the first env stays inside.
    if (group.consecutive) return Lanes(row + group.env[0], stdx::element_aligned);
    return Lanes([&](auto l) { return row[group.env[std::min(static_cast<int>(l), group.count - 1)]]; });
  }
  MPYR_LANE_INLINE LaneVec vec(const MotionFrameBatch::Field& field, int b) const { return {get(field, 3 * b), get(field, 3 * b + 1), get(field, 3 * b + 2)}; }
  MPYR_LANE_INLINE LaneVec position(int b) const { return vec(batch.body_position, b); }
  MPYR_LANE_INLINE LaneVec linear(int b) const { return vec(batch.body_linear_velocity, b); }
  MPYR_LANE_INLINE LaneVec angular(int b) const { return vec(batch.body_angular_velocity, b); }
  MPYR_LANE_INLINE std::array<Lanes, 4> quaternion(int b) const {
    return {get(batch.body_rotation, 4 * b), get(batch.body_rotation, 4 * b + 1), get(batch.body_rotation, 4 * b + 2),
            get(batch.body_rotation, 4 * b + 3)};
  }
};

MPYR_LANE_INLINE LaneVec sub(const LaneVec& a, const LaneVec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
MPYR_LANE_INLINE Lanes norm2(const LaneVec& a) { return a[0] * a[0] + a[1] * a[1] + a[2] * a[2]; }

// Rotation matrix (row-major) of a stored body quaternion, normalised on the way (the homogeneous
// form, 2 / |q|^2, needs no square root); a zero quaternion is the identity, as in quat_normalized.
// Matrices make the many vector rotations of an observation cheap: 9 products each.
struct Rotation {
  Lanes m[9];
  MPYR_LANE_INLINE LaneVec apply(const LaneVec& v) const {
    return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2], m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
  }
  MPYR_LANE_INLINE LaneVec apply_transposed(const LaneVec& v) const {
    return {m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2], m[2] * v[0] + m[5] * v[1] + m[8] * v[2]};
  }
  MPYR_LANE_INLINE LaneVec column(int k) const { return {m[k], m[3 + k], m[6 + k]}; }
};

MPYR_LANE_INLINE Rotation rotation_of(const Frame& f, int b) {
  const auto [w, x, y, z] = f.quaternion(b);
  const Lanes norm2 = w * w + x * x + y * y + z * z;
  Lanes s = 2.0 / norm2;
  stdx::where(!(norm2 > 0.0), s) = 0.0;
  return {{1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),  //
           s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x),  //
           s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)}};
}

// The rotation matrices of a group's 24 bodies, made once for all the terms that use them.
struct BodyRotations {
  Rotation body[kBodies];
  explicit BodyRotations(const Frame& f) {
    for (int b = 0; b < kBodies; ++b) body[b] = rotation_of(f, b);
  }
};

// Inverse heading Rz(-yaw) of a root rotation, yaw = atan2 of the floor part of the root's x axis:
// cos and sin of the yaw are that part's direction, no trigonometry needed. A vertical x axis
// (no heading) gives the identity, as atan2(0, 0) = 0 would.
struct Heading {
  Lanes c = 1.0, s = 0.0;  // cos(yaw), sin(yaw)
  explicit Heading(const Rotation& root) {
    const Lanes x = root.m[0], y = root.m[3], r = stdx::sqrt(x * x + y * y);
    stdx::where(r > 0.0, c) = x / r;
    stdx::where(r > 0.0, s) = y / r;
  }
  MPYR_LANE_INLINE LaneVec apply(const LaneVec& v) const { return {c * v[0] + s * v[1], c * v[1] - s * v[0], v[2]}; }
  MPYR_LANE_INLINE LaneVec undo_x() const { return {c, s, Lanes(0.0)}; }  // H^T e_x
};

// Writes lane values one after another, as floats, into the rows of a group's envs. They are
// collected in a buffer, one vector store per value, and copied out row by row when the writer
// goes: storing every value straight into 8 rows took a lane extract and a store each (1.3x
// slower observations).
class RowWriter {
 public:
  // Env e's row starts at out + e * row_size.
  RowWriter(float* out, int row_size, const EnvGroup& g) : count_(g.count) {
    for (int l = 0; l < count_; ++l) rows_[l] = out + static_cast<std::size_t>(g.env[l]) * static_cast<std::size_t>(row_size);
  }
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;
  ~RowWriter() {
    for (int l = 0; l < count_; ++l) {
      float* row = rows_[l];
      for (int k = 0; k < next_; ++k) row[k] = buffer_[k][l];
    }
  }
  MPYR_LANE_INLINE void put(const Lanes& v) {
    stdx::static_simd_cast<FloatLanes>(v).copy_to(buffer_[next_], stdx::element_aligned);
    ++next_;
  }
  MPYR_LANE_INLINE void put3(const LaneVec& v) {
    for (const Lanes& x : v) put(x);
  }
  // 6D rotation (PHC's tangent-normal) of H R: the rotated x axis, then the rotated z axis.
  MPYR_LANE_INLINE void put6(const Heading& heading, const Rotation& r) {
    put3(heading.apply(r.column(0)));
    put3(heading.apply(r.column(2)));
  }

 private:
  float* rows_[kLanes] = {};
  int count_;
  int next_ = 0;
  alignas(32) float buffer_[kTrackingObservationSize][kLanes];  // the longest row: proprioception and reference
};

void write_proprioception(const Frame& f, const BodyRotations& rot, const Heading& heading, RowWriter& o) {
  const LaneVec root = f.position(0);
  o.put(root[2]);
  for (int b = 1; b < kBodies; ++b) o.put3(heading.apply(sub(f.position(b), root)));
  for (int b = 0; b < kBodies; ++b) o.put6(heading, rot.body[b]);
  for (int b = 0; b < kBodies; ++b) o.put3(heading.apply(f.linear(b)));
  for (int b = 0; b < kBodies; ++b) o.put3(heading.apply(f.angular(b)));
}

void write_reference_observation(const Frame& f, const BodyRotations& sim, const Frame& r, const BodyRotations& ref,
                                 const Heading& heading, RowWriter& o) {
  const LaneVec root = f.position(0);
  for (int b = 0; b < kBodies; ++b) o.put3(heading.apply(sub(r.position(b), f.position(b))));
  // Rotation difference M = R_ref R_sim^T (world), conjugated into the heading frame: its 6D is
  // H M H^T e_x and H M H^T e_z, where H^T leaves e_z alone.
  const LaneVec z_axis = {Lanes(0.0), Lanes(0.0), Lanes(1.0)};
  for (int b = 0; b < kBodies; ++b) {
    o.put3(heading.apply(ref.body[b].apply(sim.body[b].apply_transposed(heading.undo_x()))));
    o.put3(heading.apply(ref.body[b].apply(sim.body[b].apply_transposed(z_axis))));
  }
  for (int b = 0; b < kBodies; ++b) o.put3(heading.apply(sub(r.linear(b), f.linear(b))));
  for (int b = 0; b < kBodies; ++b) o.put3(heading.apply(sub(r.angular(b), f.angular(b))));
  for (int b = 0; b < kBodies; ++b) o.put3(heading.apply(sub(r.position(b), root)));
  for (int b = 0; b < kBodies; ++b) o.put6(heading, ref.body[b]);
}

// Geodesic angle between two stored rotations per lane, as quat_angle_between of the normalised
// quaternions: the atan2 of the relative rotation's vector and scalar parts does not change when
// both are scaled by the quaternions' lengths. A zero quaternion is the identity.
MPYR_LANE_INLINE Lanes angle_between(std::array<Lanes, 4> a, std::array<Lanes, 4> b) {
  for (auto* q : {&a, &b}) {
    const auto zero = !((*q)[0] * (*q)[0] + (*q)[1] * (*q)[1] + (*q)[2] * (*q)[2] + (*q)[3] * (*q)[3] > 0.0);
    stdx::where(zero, (*q)[0]) = 1.0;
  }
  const Lanes dot = stdx::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  // Vector part of conj(a) b.
  const Lanes x = a[0] * b[1] - a[1] * b[0] - a[2] * b[3] + a[3] * b[2];
  const Lanes y = a[0] * b[2] + a[1] * b[3] - a[2] * b[0] - a[3] * b[1];
  const Lanes z = a[0] * b[3] - a[1] * b[2] + a[2] * b[1] - a[3] * b[0];
  const Lanes vec = stdx::sqrt(x * x + y * y + z * z);
  return Lanes([&](auto l) { return 2.0 * std::atan2(vec[l], dot[l]); });
}

void check(const MotionFrameBatch& a, std::span<float> out, int width, const char* what) {
  if (out.size() != static_cast<std::size_t>(a.num_envs) * static_cast<std::size_t>(width))
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(a.num_envs) + " x " + std::to_string(width) +
                                " outputs, found " + std::to_string(out.size()));
}

}  // namespace

void proprioception(const MotionFrameBatch& humanoid, std::span<float> out) {
  check(humanoid, out, kProprioceptionSize, "proprioception");
  for_each_group(humanoid.num_envs, nullptr, [&](const EnvGroup& g) {
    const Frame f{humanoid, g};
    const BodyRotations rot(f);
    RowWriter o(out.data(), kProprioceptionSize, g);
    write_proprioception(f, rot, Heading(rot.body[0]), o);
  });
}

void reference_observation(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, std::span<float> out) {
  check(humanoid, out, kReferenceObservationSize, "reference_observation");
  if (reference.num_envs != humanoid.num_envs) throw std::invalid_argument("reference_observation: batches differ in size");
  for_each_group(humanoid.num_envs, nullptr, [&](const EnvGroup& g) {
    const Frame f{humanoid, g}, r{reference, g};
    const BodyRotations sim(f), ref(r);
    RowWriter o(out.data(), kReferenceObservationSize, g);
    write_reference_observation(f, sim, r, ref, Heading(sim.body[0]), o);
  });
}

void tracking_observation(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, const std::uint8_t* mask, float* out) {
  if (reference.num_envs != humanoid.num_envs) throw std::invalid_argument("tracking_observation: batches differ in size");
  for_each_group(humanoid.num_envs, mask, [&](const EnvGroup& g) {
    const Frame f{humanoid, g}, r{reference, g};
    const BodyRotations sim(f), ref(r);
    const Heading heading(sim.body[0]);
    RowWriter o(out, kTrackingObservationSize, g);
    write_proprioception(f, sim, heading, o);
    write_reference_observation(f, sim, r, ref, heading, o);
  });
}

void tracking_reward(const MotionFrameBatch& humanoid, const MotionFrameBatch& reference, std::span<float> reward,
                     std::span<std::uint8_t> terminated, const TrackingRewardConfig& c) {
  const auto n = static_cast<std::size_t>(humanoid.num_envs);
  if (reference.num_envs != humanoid.num_envs || reward.size() != n || terminated.size() != n)
    throw std::invalid_argument("tracking_reward: batches and outputs differ in size");
  for_each_group(humanoid.num_envs, nullptr, [&](const EnvGroup& g) {
    const Frame f{humanoid, g}, r{reference, g};
    Lanes e_pos = 0, e_rot = 0, e_vel = 0, e_ang = 0, worst = 0, distance_sum = 0;
    for (int b = 0; b < kBodies; ++b) {
      const Lanes d2 = norm2(sub(r.position(b), f.position(b)));
      e_pos += d2;
      worst = stdx::max(worst, d2);
      if (c.termination_by_mean) distance_sum += stdx::sqrt(d2);
      const Lanes angle = angle_between(r.quaternion(b), f.quaternion(b));
      e_rot += angle * angle;
      e_vel += norm2(sub(r.linear(b), f.linear(b)));
      e_ang += norm2(sub(r.angular(b), f.angular(b)));
    }
    e_pos /= kBodies, e_rot /= kBodies, e_vel /= kBodies, e_ang /= kBodies;
    for (int l = 0; l < g.count; ++l) {
      const auto e = static_cast<std::size_t>(g.env[l]);
      reward[e] = static_cast<float>(c.weight_position * std::exp(-c.scale_position * e_pos[l]) +
                                     c.weight_rotation * std::exp(-c.scale_rotation * e_rot[l]) +
                                     c.weight_velocity * std::exp(-c.scale_velocity * e_vel[l]) +
                                     c.weight_angular_velocity * std::exp(-c.scale_angular_velocity * e_ang[l]));
      terminated[e] = c.termination_by_mean ? (distance_sum[l] / kBodies > c.termination_distance ? 1 : 0)
                                            : (worst[l] > c.termination_distance * c.termination_distance ? 1 : 0);
    }
  });
}

}  // namespace mpyr::humanoid
