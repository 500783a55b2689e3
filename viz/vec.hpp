// Small 3-vector and quaternion helpers for the software renderer (double precision, z up).
#pragma once

#include <cmath>

namespace mpyr::viz {

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 normalized(V3 a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : V3{0, 0, 1};
}

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline V3 rotate(Quat q, V3 v) {
  // v' = v + 2w(u x v) + 2u x (u x v), u the vector part; assumes a unit quaternion.
  const V3 u{q.x, q.y, q.z};
  const V3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

// A rigid pose: world = pos + rotate(quat, local).
struct Pose {
  V3 pos;
  Quat quat;
  V3 apply(V3 local) const { return pos + rotate(quat, local); }
  Pose compose(const Pose& child) const { return {apply(child.pos), quat * child.quat}; }
};

// Reads x y z qw qx qy qz as stored in trajectory files; normalises the quaternion.
inline Pose pose_from(const float* p) {
  Quat q{p[3], p[4], p[5], p[6]};
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (n > 0) q = {q.w / n, q.x / n, q.y / n, q.z / n};
  return {{p[0], p[1], p[2]}, n > 0 ? q : Quat{}};
}

}  // namespace mpyr::viz
