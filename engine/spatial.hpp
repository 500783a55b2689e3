// Spatial (6-D) algebra over lane types: motion vectors [angular; linear], force vectors
// [torque; force] and rigid-body inertias, all in world axes about a reference point c (the
// position of the body's tree root). Using a nearby point keeps float arithmetic well conditioned.
#pragma once

#include "engine/lane_math.hpp"

namespace mpyr::engine {

template <class L>
struct Motion {
  Vec3<L> angular, linear;  // linear = velocity of the point that coincides with c
};

template <class L>
struct Force {
  Vec3<L> torque, force;  // torque about c
};

// Inertia of a rigid body about c: rotational inertia about c (symmetric), first moment
// h = m (com - c), mass m.
template <class L>
struct SpatialInertia {
  L ixx, iyy, izz, ixy, ixz, iyz;
  Vec3<L> h;
  L mass;
};

template <class L>
MPYR_LANE_INLINE Motion<L> operator+(const Motion<L>& a, const Motion<L>& b) {
  return {a.angular + b.angular, a.linear + b.linear};
}
template <class L>
MPYR_LANE_INLINE Motion<L> operator*(const L& s, const Motion<L>& a) {
  return {s * a.angular, s * a.linear};
}
template <class L>
MPYR_LANE_INLINE Force<L> operator+(const Force<L>& a, const Force<L>& b) {
  return {a.torque + b.torque, a.force + b.force};
}
template <class L>
MPYR_LANE_INLINE Force<L>& operator+=(Force<L>& a, const Force<L>& b) {
  a.torque += b.torque;
  a.force += b.force;
  return a;
}
template <class L>
MPYR_LANE_INLINE L dot(const Motion<L>& s, const Force<L>& f) {
  return dot(s.angular, f.torque) + dot(s.linear, f.force);
}
template <class L>
MPYR_LANE_INLINE Motion<L> zero_motion() {
  const L z = splat<L>(0.0);
  return {{z, z, z}, {z, z, z}};
}
template <class L>
MPYR_LANE_INLINE Force<L> zero_force() {
  const L z = splat<L>(0.0);
  return {{z, z, z}, {z, z, z}};
}

// Motion cross product a x b (derivative of b moving with velocity a).
template <class L>
MPYR_LANE_INLINE Motion<L> cross_motion(const Motion<L>& a, const Motion<L>& b) {
  return {cross(a.angular, b.angular), cross(a.angular, b.linear) + cross(a.linear, b.angular)};
}

// Force cross product a x* f.
template <class L>
MPYR_LANE_INLINE Force<L> cross_force(const Motion<L>& a, const Force<L>& f) {
  return {cross(a.angular, f.torque) + cross(a.linear, f.force), cross(a.angular, f.force)};
}

template <class L>
MPYR_LANE_INLINE Force<L> operator*(const SpatialInertia<L>& I, const Motion<L>& v) {
  const Vec3<L>& w = v.angular;
  Force<L> f;
  f.torque = Vec3<L>{I.ixx * w.x + I.ixy * w.y + I.ixz * w.z, I.ixy * w.x + I.iyy * w.y + I.iyz * w.z,
                     I.ixz * w.x + I.iyz * w.y + I.izz * w.z} +
             cross(I.h, v.linear);
  f.force = I.mass * v.linear - cross(I.h, w);
  return f;
}

template <class L>
MPYR_LANE_INLINE SpatialInertia<L>& operator+=(SpatialInertia<L>& a, const SpatialInertia<L>& b) {
  a.ixx += b.ixx;
  a.iyy += b.iyy;
  a.izz += b.izz;
  a.ixy += b.ixy;
  a.ixz += b.ixz;
  a.iyz += b.iyz;
  a.h += b.h;
  a.mass += b.mass;
  return a;
}

// Inertia of a body of mass m whose com is at `offset` = com - c, with rotational inertia
// `inertia_com` about the com in world axes.
template <class L>
MPYR_LANE_INLINE SpatialInertia<L> spatial_inertia(const L& m, const Vec3<L>& offset, const Mat3<L>& inertia_com) {
  const Vec3<L>& d = offset;
  const L dd = dot(d, d);
  SpatialInertia<L> I;
  I.ixx = inertia_com.m[0] + m * (dd - d.x * d.x);
  I.iyy = inertia_com.m[4] + m * (dd - d.y * d.y);
  I.izz = inertia_com.m[8] + m * (dd - d.z * d.z);
  I.ixy = inertia_com.m[1] - m * d.x * d.y;
  I.ixz = inertia_com.m[2] - m * d.x * d.z;
  I.iyz = inertia_com.m[5] - m * d.y * d.z;
  I.h = m * d;
  I.mass = m;
  return I;
}

}  // namespace mpyr::engine
