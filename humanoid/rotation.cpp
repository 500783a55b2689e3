// Rotation toolkit: quaternion algebra and the Euler decomposition for any Tait-Bryan order.
#include "humanoid/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mpyr::humanoid {

Quat quat_multiply(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat quat_conjugate(const Quat& q) { return {q[0], -q[1], -q[2], -q[3]}; }

Quat quat_normalized(const Quat& q) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(norm > 0.0)) return quat_identity();
  return {q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm};
}

Vec3 quat_rotate(const Quat& q, const Vec3& v) {
  const Quat p = quat_multiply(quat_multiply(q, {0.0, v[0], v[1], v[2]}), quat_conjugate(q));
  return {p[1], p[2], p[3]};
}

Quat quat_from_axis_rotation(int axis, double angle_rad) {
  Quat q{std::cos(0.5 * angle_rad), 0.0, 0.0, 0.0};
  q[1 + axis] = std::sin(0.5 * angle_rad);
  return q;
}

Quat quat_from_rotation_vector(const Vec3& r) {
  const double angle = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  if (angle < 1e-12) return quat_normalized({1.0, 0.5 * r[0], 0.5 * r[1], 0.5 * r[2]});
  const double s = std::sin(0.5 * angle) / angle;
  return {std::cos(0.5 * angle), s * r[0], s * r[1], s * r[2]};
}

double quat_angle_between(const Quat& a, const Quat& b) {
  const double dot = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  // atan2 of the relative rotation's vector and scalar parts stays accurate near 0, where
  // acos(dot) loses half of the digits.
  const Quat rel = quat_multiply(quat_conjugate(a), b);
  const double vec = std::sqrt(rel[1] * rel[1] + rel[2] * rel[2] + rel[3] * rel[3]);
  return 2.0 * std::atan2(vec, std::min(1.0, dot));
}

Quat quat_from_matrix(const std::array<double, 9>& m) {
  const double trace = m[0] + m[4] + m[8];
  Quat q;
  if (trace > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    q = {0.25 * s, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s};
  } else if (m[0] > m[4] && m[0] > m[8]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0] - m[4] - m[8]);
    q = {(m[7] - m[5]) / s, 0.25 * s, (m[1] + m[3]) / s, (m[2] + m[6]) / s};
  } else if (m[4] > m[8]) {
    const double s = 2.0 * std::sqrt(1.0 + m[4] - m[0] - m[8]);
    q = {(m[2] - m[6]) / s, (m[1] + m[3]) / s, 0.25 * s, (m[5] + m[7]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[8] - m[0] - m[4]);
    q = {(m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, 0.25 * s};
  }
  return quat_normalized(q);
}

Quat quat_between_directions(const Vec3& from, const Vec3& to) {
  const auto unit = [](const Vec3& v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return Vec3{v[0] / n, v[1] / n, v[2] / n};
  };
  const Vec3 u = unit(from), v = unit(to);
  const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  if (dot < -1.0 + 1e-12) {
    // Any axis perpendicular to u: cross with the coordinate axis least aligned with it.
    const int least = std::fabs(u[0]) < std::fabs(u[1]) ? (std::fabs(u[0]) < std::fabs(u[2]) ? 0 : 2)
                                                        : (std::fabs(u[1]) < std::fabs(u[2]) ? 1 : 2);
    Vec3 e{0, 0, 0};
    e[static_cast<std::size_t>(least)] = 1.0;
    const Vec3 axis = unit({u[1] * e[2] - u[2] * e[1], u[2] * e[0] - u[0] * e[2], u[0] * e[1] - u[1] * e[0]});
    return {0.0, axis[0], axis[1], axis[2]};
  }
  return quat_normalized({1.0 + dot, u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]});
}

bool is_valid_euler_axes(const EulerAxes& axes) {
  for (int a : axes)
    if (a < 0 || a > 2) return false;
  return axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2];
}

Quat euler_to_quat(const EulerAxes& axes, const Vec3& angles_rad) {
  Quat q = quat_identity();
  for (int i = 0; i < 3; ++i) q = quat_multiply(q, quat_from_axis_rotation(axes[i], angles_rad[i]));
  return q;
}

Vec3 quat_to_euler(const EulerAxes& axes, const Quat& q_in) {
  if (!is_valid_euler_axes(axes)) throw std::invalid_argument("quat_to_euler: axes must be a permutation of x, y, z");
  const Quat q = quat_normalized(q_in);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  const int i = axes[0], j = axes[1], k = axes[2];
  // s = +1 for the cyclic orders (xyz, yzx, zxy), -1 for the others; with it one set of formulas
  // covers all six orders (derived from R = Ri(a) Rj(b) Rk(c) written out for xyz).
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double cos_b = std::hypot(m[i][i], m[i][j]);
  Vec3 angles;
  angles[1] = std::atan2(s * m[i][k], cos_b);
  // Near the pole the first angle comes from tiny matrix entries and is imprecise; the last angle
  // is then solved from Ri(-a) R = Rj(b) Rk(c), so the three recompose R to full precision anyway.
  angles[0] = cos_b > 1e-12 ? std::atan2(-s * m[j][k], m[k][k]) : 0.0;
  const double ca = std::cos(angles[0]), sa = std::sin(angles[0]);
  angles[2] = std::atan2(s * ca * m[j][i] + sa * m[k][i], ca * m[j][j] + s * sa * m[k][j]);
  return angles;
}

Vec3 quat_to_rotation_vector(const Quat& q_in) {
  // Shortest arc: q and -q are one rotation, pick w >= 0 so the angle is at most pi.
  const Quat q = q_in[0] < 0 ? Quat{-q_in[0], -q_in[1], -q_in[2], -q_in[3]} : q_in;
  const double s = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // atan2 keeps full precision for small angles, where acos(w) would not.
  const double angle = 2.0 * std::atan2(s, q[0]);
  const double factor = s < 1e-12 ? 2.0 : angle / s;
  return {factor * q[1], factor * q[2], factor * q[3]};
}

Quat quat_slerp(const Quat& a, const Quat& b_in, double t) {
  Quat b = b_in;
  if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0) b = {-b[0], -b[1], -b[2], -b[3]};
  const Vec3 delta = quat_to_rotation_vector(quat_multiply(quat_conjugate(a), b));
  return quat_normalized(quat_multiply(a, quat_from_rotation_vector({t * delta[0], t * delta[1], t * delta[2]})));
}

}  // namespace mpyr::humanoid
