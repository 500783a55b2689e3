// Analytic narrow-phase kernels for the pairs the humanoid meets every step: plane against
// sphere, capsule and box, and sphere/capsule pairs. Written once over a lane type L (see
// lane.hpp): branch-free, every lane runs the same instructions, finite output for finite input.
#pragma once

#include <array>

#include "engine/lane.hpp"
#include "engine/lane_math.hpp"

namespace mpyr::engine {

// One potential contact between geom A (the kernel's first argument) and geom B. Candidates are
// produced whether or not the geoms touch; the contact stage keeps those within its margin.
template <class L>
struct ContactCandidate {
  L distance;        // signed distance between the two surfaces (m); negative = penetration
  Vec3<L> normal;    // unit, world frame, pointing from geom A (first argument) to geom B
  Vec3<L> position;  // world frame, midway between the two surfaces
};

// Geometry of one geom in the world frame, one value per lane.
template <class L>
struct PlaneGeom {
  Vec3<L> point;   // any point on the plane
  Vec3<L> normal;  // unit; the solid side is below (opposite the normal), as for a ground
};
template <class L>
struct SphereGeom {
  Vec3<L> center;
  L radius;
};
template <class L>
struct CapsuleGeom {
  Vec3<L> center;
  Vec3<L>
      axis;  // unit; the segment runs from center - half_length*axis to center + half_length*axis
  L radius;
  L half_length;  // >= 0; 0 makes the capsule a sphere
};
template <class L>
struct BoxGeom {
  Vec3<L> center;
  Mat3<L> rotation;    // columns are the box axes in the world frame
  Vec3<L> half_sizes;  // along the box axes
};

// Each kernel is flattened: GCC 12 leaves the small lane_math.hpp helpers (select, dot) and
// the ones below out of line in large translation units ("call is cold", unit-growth limits),
// which for FloatPack costs a round trip through memory per call, about half the kernel time.
#define MPYR_COLLISION_KERNEL [[gnu::flatten]] inline

namespace collision_detail {

// Thresholds depend on the precision of the lane: a float lane cannot resolve directions of
// vectors much shorter than its rounding noise on metre-scale coordinates.
template <class L>
struct Tolerance;
template <>
struct Tolerance<double> {
  static constexpr double tiny_squared_length = 1e-24;  // m^2: below this a vector has no direction
  static constexpr double parallel_sin_squared =
      1e-12;  // 1 - cos^2 below this: treat axes as parallel
};
template <>
struct Tolerance<FloatPack> {
  static constexpr double tiny_squared_length = 1e-12;
  static constexpr double parallel_sin_squared = 1e-6;
};

// min / max / clamp as blends. lane.hpp's lane_min, lane_max and clamp wrap stdx::min/max, which
// libstdc++ 12 declares with an optimize("finite-math-only") attribute; GCC then refuses to
// inline the wrappers ("optimization level attribute mismatch") and every use becomes a call
// through memory. A compare and a blend inline, and are exact for the finite values used here.
template <class L>
inline L min_of(const L& a, const L& b) {
  return select(a < b, a, b);
}
template <class L>
inline L max_of(const L& a, const L& b) {
  return select(a > b, a, b);
}
template <class L>
inline L clamp_to(const L& x, const L& lo, const L& hi) {
  return min_of(max_of(x, lo), hi);
}

template <class L>
inline Vec3<L> midpoint(const Vec3<L>& a, const Vec3<L>& b) {
  return splat<L>(0.5) * (a + b);
}

// v / |v| where |v|^2 > min_squared_length, `fallback` elsewhere. The division is guarded so that
// the unused branch cannot produce a NaN either (both sides of a select are always evaluated).
template <class L>
inline Vec3<L> normalize_or(const Vec3<L>& v, const Vec3<L>& fallback, double min_squared_length) {
  const L length_squared = squared_norm(v);
  const L floor = splat<L>(min_squared_length);
  const L inverse_length = splat<L>(1.0) / lane_sqrt(max_of(length_squared, floor));
  return select(length_squared > floor, inverse_length * v, fallback);
}

// A unit vector perpendicular to `u`, a deterministic function of u. Crossing with the world axis
// least aligned with u keeps the cross product at least sqrt(2/3)|u| long, so the normalisation is
// well conditioned; u = 0 yields world x.
template <class L>
inline Vec3<L> any_perpendicular(const Vec3<L>& u) {
  const L ax = lane_abs(u.x), ay = lane_abs(u.y), az = lane_abs(u.z);
  const auto use_x = (ax <= ay) && (ax <= az);
  const auto use_y = !use_x && (ay <= az);
  const L zero = splat<L>(0.0), one = splat<L>(1.0);
  const Vec3<L> world_axis{select(use_x, one, zero), select(use_y, one, zero),
                           select(use_x || use_y, zero, one)};
  return normalize_or(cross(u, world_axis), Vec3<L>{one, zero, zero},
                      Tolerance<L>::tiny_squared_length);
}

// Contact of two spheres whose centres are `center_a`, `center_b`; `normal` must be the unit
// direction from a to b (or a fallback when the centres coincide). Shared by every kernel whose
// geometry reduces to two spheres once the closest points of the core segments are known.
template <class L>
inline ContactCandidate<L> sphere_pair_contact(const Vec3<L>& center_a, const L& radius_a,
                                               const Vec3<L>& center_b, const L& radius_b,
                                               const Vec3<L>& normal) {
  // Projecting on the normal instead of taking |b - a| gives the same value when the normal is the
  // true direction and ~0 when it is a fallback for coincident centres, with no extra sqrt.
  const L centre_distance = dot(normal, center_b - center_a);
  ContactCandidate<L> c;
  c.distance = centre_distance - radius_a - radius_b;
  c.normal = normal;
  // Midpoint of the deepest points a + r_a n and b - r_b n.
  c.position = midpoint(center_a, center_b) + (splat<L>(0.5) * (radius_a - radius_b)) * normal;
  return c;
}

template <class L>
inline ContactCandidate<L> point_plane_contact(const PlaneGeom<L>& plane, const Vec3<L>& point) {
  ContactCandidate<L> c;
  c.distance = dot(point - plane.point, plane.normal);
  c.normal = plane.normal;
  c.position = point - (splat<L>(0.5) * c.distance) * plane.normal;
  return c;
}

}  // namespace collision_detail

// ---- plane pairs: the plane is geom A, so every normal is the plane normal ----

template <class L>
MPYR_COLLISION_KERNEL ContactCandidate<L> collide_plane_sphere(const PlaneGeom<L>& plane,
                                                               const SphereGeom<L>& sphere) {
  const Vec3<L> lowest_point = sphere.center - sphere.radius * plane.normal;
  return collision_detail::point_plane_contact(plane, lowest_point);
}

// Candidate 0 is the end sphere at center + half_length*axis, candidate 1 the one at
// center - half_length*axis. Two fixed slots let a capsule lying on the ground rest on both ends
// instead of see-sawing on whichever end happens to be deeper.
template <class L>
MPYR_COLLISION_KERNEL std::array<ContactCandidate<L>, 2> collide_plane_capsule(
    const PlaneGeom<L>& plane, const CapsuleGeom<L>& capsule) {
  const Vec3<L> half_segment = capsule.half_length * capsule.axis;
  return {
      collide_plane_sphere(plane, SphereGeom<L>{capsule.center + half_segment, capsule.radius}),
      collide_plane_sphere(plane, SphereGeom<L>{capsule.center - half_segment, capsule.radius})};
}

// Four candidates: the corners of the box face whose outward normal is most opposed to the plane
// normal (largest |box axis . plane normal|, lowest axis index on ties). Why that face: a box
// settling on the ground ends up resting on it, and its four corners are then exactly the
// support polygon the contact solver needs; a fixed count of four keeps the contact slots
// lockstep. The deepest corner (each coordinate on the side facing the plane) lies on every face
// that faces the plane, so it is always among them; it is candidate 0. Candidates 1 and 2 flip
// it along the face's first and second in-face axes (cyclic order after the face axis),
// candidate 3 along both.
template <class L>
MPYR_COLLISION_KERNEL std::array<ContactCandidate<L>, 4> collide_plane_box(
    const PlaneGeom<L>& plane, const BoxGeom<L>& box) {
  const Vec3<L> axis[3] = {column(box.rotation, 0), column(box.rotation, 1),
                           column(box.rotation, 2)};
  const L half[3] = {box.half_sizes.x, box.half_sizes.y, box.half_sizes.z};
  Vec3<L> towards_plane[3];  // half-size offsets from the centre to the side facing the plane
  L facing[3];               // |cos| between each box axis and the plane normal
  for (int i = 0; i < 3; ++i) {
    const L cosine = dot(axis[i], plane.normal);
    const L side = select(cosine > splat<L>(0.0), splat<L>(-1.0), splat<L>(1.0));
    towards_plane[i] = (side * half[i]) * axis[i];
    facing[i] = lane_abs(cosine);
  }
  const auto face_x = (facing[0] >= facing[1]) && (facing[0] >= facing[2]);
  const auto face_y = !face_x && (facing[1] >= facing[2]);
  // Face axis k and in-face axes k+1, k+2 (cyclic), chosen per lane.
  const Vec3<L> face =
      select(face_x, towards_plane[0], select(face_y, towards_plane[1], towards_plane[2]));
  const Vec3<L> in_face_1 =
      select(face_x, towards_plane[1], select(face_y, towards_plane[2], towards_plane[0]));
  const Vec3<L> in_face_2 =
      select(face_x, towards_plane[2], select(face_y, towards_plane[0], towards_plane[1]));
  const Vec3<L> face_center = box.center + face;
  return {collision_detail::point_plane_contact(plane, face_center + in_face_1 + in_face_2),
          collision_detail::point_plane_contact(plane, face_center - in_face_1 + in_face_2),
          collision_detail::point_plane_contact(plane, face_center + in_face_1 - in_face_2),
          collision_detail::point_plane_contact(plane, face_center - in_face_1 - in_face_2)};
}

// ---- sphere and capsule pairs ----

// Coincident centres have no contact direction; world +z is used then (deterministic, and for
// a z-up world it pushes geom B upwards, which is as good as any choice).
template <class L>
MPYR_COLLISION_KERNEL ContactCandidate<L> collide_sphere_sphere(const SphereGeom<L>& a,
                                                                const SphereGeom<L>& b) {
  const Vec3<L> up = splat3<L>(0.0, 0.0, 1.0);
  const Vec3<L> normal = collision_detail::normalize_or(
      b.center - a.center, up, collision_detail::Tolerance<L>::tiny_squared_length);
  return collision_detail::sphere_pair_contact(a.center, a.radius, b.center, b.radius, normal);
}

// A sphere centre on the capsule's segment has no contact direction; a direction perpendicular
// to the capsule axis is used then, the way out of the capsule's cylindrical part.
template <class L>
MPYR_COLLISION_KERNEL ContactCandidate<L> collide_sphere_capsule(const SphereGeom<L>& sphere,
                                                                 const CapsuleGeom<L>& capsule) {
  using namespace collision_detail;
  const L along = clamp_to(dot(sphere.center - capsule.center, capsule.axis), -capsule.half_length,
                           capsule.half_length);
  const Vec3<L> closest_on_segment = capsule.center + along * capsule.axis;
  const Vec3<L> normal =
      normalize_or(closest_on_segment - sphere.center, any_perpendicular(capsule.axis),
                   Tolerance<L>::tiny_squared_length);
  return sphere_pair_contact(sphere.center, sphere.radius, closest_on_segment, capsule.radius,
                             normal);
}

// Closest points of the two core segments, then a sphere pair between them. Segment points are
// a.center + s a.axis, s in [-a.half_length, a.half_length], and b.center + t b.axis likewise.
// The fixed sequence "s on the infinite lines, clamp; t from s, clamp; s from t, clamp" reaches
// the constrained minimum without branching: each step minimises the distance over one
// parameter exactly, so it never increases it, and it ends at the unique minimiser whenever the
// segments are not parallel. For parallel segments every s over the overlap is a minimiser; the
// middle of the overlap is chosen so that two capsules lying side by side touch at the centre
// of their common stretch rather than at an end.
template <class L>
MPYR_COLLISION_KERNEL ContactCandidate<L> collide_capsule_capsule(const CapsuleGeom<L>& a,
                                                                  const CapsuleGeom<L>& b) {
  using namespace collision_detail;
  using Tol = Tolerance<L>;
  const Vec3<L> b_to_a = a.center - b.center;
  const L cos_axes = dot(a.axis, b.axis);
  const L a_offset = dot(a.axis, b_to_a);  // a's centre relative to b's, along a's axis
  const L b_offset = dot(b.axis, b_to_a);  // the same along b's axis
  const L sin_squared = splat<L>(1.0) - cos_axes * cos_axes;
  const auto parallel = sin_squared <= splat<L>(Tol::parallel_sin_squared);

  const L s_lines =
      (cos_axes * b_offset - a_offset) / max_of(sin_squared, splat<L>(Tol::parallel_sin_squared));
  // Parallel: b's segment projects onto a's line as [-a_offset - hb, -a_offset + hb].
  const L overlap_low = max_of(-a.half_length, -a_offset - b.half_length);
  const L overlap_high = min_of(a.half_length, -a_offset + b.half_length);
  const L s_parallel = splat<L>(0.5) * (overlap_low + overlap_high);

  L s = clamp_to(select(parallel, s_parallel, s_lines), -a.half_length, a.half_length);
  const L t = clamp_to(b_offset + cos_axes * s, -b.half_length, b.half_length);
  s = clamp_to(cos_axes * t - a_offset, -a.half_length, a.half_length);

  const Vec3<L> closest_a = a.center + s * a.axis;
  const Vec3<L> closest_b = b.center + t * b.axis;

  // Intersecting core segments: the normal of the plane the two axes span (or any
  // perpendicular of a parallel pair), turned to point from a's centre towards b's.
  Vec3<L> fallback =
      normalize_or(cross(a.axis, b.axis), any_perpendicular(a.axis), Tol::parallel_sin_squared);
  fallback = select(dot(fallback, b.center - a.center) < splat<L>(0.0), -fallback, fallback);
  const Vec3<L> normal = normalize_or(closest_b - closest_a, fallback, Tol::tiny_squared_length);
  return sphere_pair_contact(closest_a, a.radius, closest_b, b.radius, normal);
}

}  // namespace mpyr::engine

#undef MPYR_COLLISION_KERNEL
