// 3-D vectors, quaternions and rotation matrices over a lane type (see lane.hpp).
// Quaternions are (w, x, y, z), Hamilton convention, as in MuJoCo. Matrices are row-major.
#pragma once

#include "engine/lane.hpp"

namespace mpyr::engine {

template <class L>
struct Vec3 {
  L x, y, z;
};

template <class L>
struct Quat {
  L w, x, y, z;
};

// Row-major 3x3: m[3*row + col].
template <class L>
struct Mat3 {
  L m[9];
};

template <class L>
MPYR_LANE_INLINE Vec3<L> operator+(const Vec3<L>& a, const Vec3<L>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> operator-(const Vec3<L>& a, const Vec3<L>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> operator-(const Vec3<L>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> operator*(const L& s, const Vec3<L>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L>& operator+=(Vec3<L>& a, const Vec3<L>& b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
template <class L>
MPYR_LANE_INLINE Vec3<L>& operator-=(Vec3<L>& a, const Vec3<L>& b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
template <class L>
MPYR_LANE_INLINE L dot(const Vec3<L>& a, const Vec3<L>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class L>
MPYR_LANE_INLINE Vec3<L> cross(const Vec3<L>& a, const Vec3<L>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class L>
MPYR_LANE_INLINE L squared_norm(const Vec3<L>& a) {
  return dot(a, a);
}
template <class L>
MPYR_LANE_INLINE Vec3<L> select(const MaskOf<L>& m, const Vec3<L>& a, const Vec3<L>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> splat3(double x, double y, double z) {
  return {splat<L>(x), splat<L>(y), splat<L>(z)};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> splat3(const double* v) {
  return splat3<L>(v[0], v[1], v[2]);
}

// ---- rotation matrices ----
template <class L>
MPYR_LANE_INLINE Vec3<L> mul(const Mat3<L>& r, const Vec3<L>& v) {
  return {r.m[0] * v.x + r.m[1] * v.y + r.m[2] * v.z, r.m[3] * v.x + r.m[4] * v.y + r.m[5] * v.z,
          r.m[6] * v.x + r.m[7] * v.y + r.m[8] * v.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> mul_transpose(const Mat3<L>& r, const Vec3<L>& v) {
  return {r.m[0] * v.x + r.m[3] * v.y + r.m[6] * v.z, r.m[1] * v.x + r.m[4] * v.y + r.m[7] * v.z,
          r.m[2] * v.x + r.m[5] * v.y + r.m[8] * v.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> column(const Mat3<L>& r, int c) {
  return {r.m[c], r.m[3 + c], r.m[6 + c]};
}

template <class L>
MPYR_LANE_INLINE Mat3<L> to_matrix(const Quat<L>& q) {
  const L one = splat<L>(1.0), two = splat<L>(2.0);
  const L xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const L xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const L wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat3<L> r;
  r.m[0] = one - two * (yy + zz);
  r.m[1] = two * (xy - wz);
  r.m[2] = two * (xz + wy);
  r.m[3] = two * (xy + wz);
  r.m[4] = one - two * (xx + zz);
  r.m[5] = two * (yz - wx);
  r.m[6] = two * (xz - wy);
  r.m[7] = two * (yz + wx);
  r.m[8] = one - two * (xx + yy);
  return r;
}

// ---- quaternions ----
template <class L>
MPYR_LANE_INLINE Quat<L> operator*(const Quat<L>& a, const Quat<L>& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
template <class L>
MPYR_LANE_INLINE Quat<L> conjugate(const Quat<L>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}
template <class L>
MPYR_LANE_INLINE Vec3<L> rotate(const Quat<L>& q, const Vec3<L>& v) {
  // v + 2 w (u x v) + 2 u x (u x v), u = vector part
  const Vec3<L> u{q.x, q.y, q.z};
  const Vec3<L> t = splat<L>(2.0) * cross(u, v);
  return v + q.w * t + cross(u, t);
}
template <class L>
MPYR_LANE_INLINE Quat<L> normalized(const Quat<L>& q) {
  const L inv = splat<L>(1.0) / lane_sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}
// Rotation by `angle` (rad) about a unit axis.
template <class L>
MPYR_LANE_INLINE Quat<L> axis_angle(const Vec3<L>& unit_axis, const L& angle) {
  const L half = splat<L>(0.5) * angle;
  const L s = lane_sin(half);
  return {lane_cos(half), s * unit_axis.x, s * unit_axis.y, s * unit_axis.z};
}
template <class L>
MPYR_LANE_INLINE Quat<L> splat_quat(const double* q) {
  return {splat<L>(q[0]), splat<L>(q[1]), splat<L>(q[2]), splat<L>(q[3])};
}

}  // namespace mpyr::engine
