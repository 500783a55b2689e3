// Small rotation toolkit of the motion importers: quaternions (w, x, y, z, Hamilton, as in the
// engine), axis rotations and Tait-Bryan Euler angles in any axis order, in double precision.
#pragma once

#include <array>

namespace mpyr::humanoid {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z), unit length

// Axis indices 0 = x, 1 = y, 2 = z, composed left to right: R = R[a0](e0) * R[a1](e1) * R[a2](e2).
// Read as intrinsic rotations (about the already rotated axes) in the listed order, which is the
// BVH channel convention. The three axes must be distinct (a permutation of 0, 1, 2).
using EulerAxes = std::array<int, 3>;

constexpr Quat quat_identity() { return {1.0, 0.0, 0.0, 0.0}; }
Quat quat_multiply(const Quat& a, const Quat& b);
Quat quat_conjugate(const Quat& q);
Quat quat_normalized(const Quat& q);
Vec3 quat_rotate(const Quat& q, const Vec3& v);
Quat quat_from_axis_rotation(int axis, double angle_rad);
// Unit quaternion of an axis-angle vector (direction = axis, norm = angle in rad).
Quat quat_from_rotation_vector(const Vec3& rotation_vector);
// Geodesic angle (rad, in [0, pi]) between two rotations; q and -q are the same rotation.
double quat_angle_between(const Quat& a, const Quat& b);
// Rotation vector (axis * angle, angle in [0, pi]) of q; inverse of quat_from_rotation_vector.
Vec3 quat_to_rotation_vector(const Quat& q);
// Shortest-arc spherical interpolation, t in [0, 1] (a at 0, b at 1).
Quat quat_slerp(const Quat& a, const Quat& b, double t);

// Rotation of a proper orthonormal row-major matrix (Shepperd's method, stable for every angle).
Quat quat_from_matrix(const std::array<double, 9>& m);
// Smallest rotation taking direction `from` onto direction `to` (neither needs unit length; both
// must be non-zero). Opposite directions give a half turn about an axis perpendicular to `from`.
Quat quat_between_directions(const Vec3& from, const Vec3& to);

bool is_valid_euler_axes(const EulerAxes& axes);
Quat euler_to_quat(const EulerAxes& axes, const Vec3& angles_rad);
// Inverse of euler_to_quat: middle angle in [-pi/2, pi/2], outer angles in (-pi, pi]. At the
// gimbal singularity (middle angle +-pi/2) the first angle is set to 0.
Vec3 quat_to_euler(const EulerAxes& axes, const Quat& q);

}  // namespace mpyr::humanoid
