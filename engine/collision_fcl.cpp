// FCL narrow phase: converts GeomShape to FCL geometry, picks per pair the FCL query that is
// exact or best conditioned, and turns FCL's per-pair conventions into ContactCandidate's. The
// FCL conventions relied on are pinned down in tests/engine/collision_primitives_test.cpp.
#include "engine/collision_fcl.hpp"

#include <fcl/fcl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace mpyr::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d to_eigen(const Vec3d& v) { return {v[0], v[1], v[2]}; }
Vec3<double> to_vec3(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Matrix3d rotation_of(const GeomShape& g) {
  Matrix3d r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r(row, col) = g.rotation_world[3 * row + col];
  return r;
}

fcl::Transform3d transform_of(const GeomShape& g) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rotation_of(g);
  tf.translation() = to_eigen(g.position_world);
  return tf;
}

// FCL sizes are full lengths (box sides, capsule cylinder length); ours are halves.
std::shared_ptr<fcl::CollisionGeometryd> geometry_of(const GeomShape& g) {
  switch (g.type) {
    case GeomType::Plane:
      // Halfspace, not fcl::Plane: fcl::Plane is a two-sided sheet (a sphere below it is pushed
      // down) and reports the projected centre as the position, not the midpoint.
      return std::make_shared<fcl::Halfspaced>(Vector3d::UnitZ(), 0.0);
    case GeomType::Sphere:
      return std::make_shared<fcl::Sphered>(g.size[0]);
    case GeomType::Capsule:
      return std::make_shared<fcl::Capsuled>(g.size[0], 2.0 * g.size[1]);
    case GeomType::Box:
      return std::make_shared<fcl::Boxd>(2.0 * g.size[0], 2.0 * g.size[1], 2.0 * g.size[2]);
  }
  throw std::invalid_argument("collide_fcl: unknown geom type " +
                              std::to_string(static_cast<int>(g.type)));
}

// max over the points x of geom g of x . direction (g convex, not a plane).
double support(const GeomShape& g, const Vector3d& direction) {
  const Matrix3d r = rotation_of(g);
  const double centre = to_eigen(g.position_world).dot(direction);
  switch (g.type) {
    case GeomType::Sphere:
      return centre + g.size[0];
    case GeomType::Capsule:
      return centre + g.size[1] * std::abs(r.col(2).dot(direction)) + g.size[0];
    case GeomType::Box:
      return centre + g.size[0] * std::abs(r.col(0).dot(direction)) +
             g.size[1] * std::abs(r.col(1).dot(direction)) +
             g.size[2] * std::abs(r.col(2).dot(direction));
    case GeomType::Plane:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

// Lowest point of a non-plane geom along `up`, with the choices FCL's halfspace routines make
// on ties: the capsule end at +axis, the box corner at +axis for axes lying in the plane.
Vector3d lowest_point(const GeomShape& g, const Vector3d& up) {
  const Matrix3d r = rotation_of(g);
  Vector3d p = to_eigen(g.position_world);
  switch (g.type) {
    case GeomType::Sphere:
      return p - g.size[0] * up;
    case GeomType::Capsule: {
      const double side = r.col(2).dot(up) > 0.0 ? -1.0 : 1.0;
      return p + side * g.size[1] * r.col(2) - g.size[0] * up;
    }
    case GeomType::Box:
      for (int i = 0; i < 3; ++i) p += (r.col(i).dot(up) > 0.0 ? -g.size[i] : g.size[i]) * r.col(i);
      return p;
    case GeomType::Plane:
      break;
  }
  return p;
}

std::vector<ContactCandidate<double>> collide_plane(const GeomShape& plane, const GeomShape& other,
                                                    int max_contacts) {
  const fcl::CollisionObjectd plane_object(geometry_of(plane), transform_of(plane));
  const fcl::CollisionObjectd other_object(geometry_of(other), transform_of(other));
  fcl::CollisionRequestd request(static_cast<std::size_t>(max_contacts), true);
  fcl::CollisionResultd result;
  fcl::collide(&plane_object, &other_object, request, result);
  std::vector<ContactCandidate<double>> out;
  // With the halfspace first, FCL's normal is the plane normal (from halfspace to shape) and its
  // position the midpoint between the deepest point and the plane, as ours.
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    out.push_back({-c.penetration_depth, to_vec3(c.normal), to_vec3(c.pos)});
  }
  if (!out.empty()) return out;
  // FCL cannot measure a separated halfspace pair (its GJK has no halfspace support function and
  // crashes), so the distance of the lowest point is computed here.
  const Vector3d up = rotation_of(plane).col(2);
  const Vector3d lowest = lowest_point(other, up);
  const double distance = (lowest - to_eigen(plane.position_world)).dot(up);
  out.push_back({distance, to_vec3(up), to_vec3(lowest - 0.5 * distance * up)});
  return out;
}

// Radius by which a sphere or capsule is swept around its core (a point or a segment); 0 for a box.
double swept_radius(const GeomShape& g) {
  return g.type == GeomType::Sphere || g.type == GeomType::Capsule ? g.size[0] : 0.0;
}

// The geom without its swept radius: a sphere becomes its centre, a capsule its segment.
GeomShape core_of(GeomShape g) {
  if (g.type == GeomType::Sphere || g.type == GeomType::Capsule) g.size[0] = 0.0;
  return g;
}

struct Closest {
  double distance;
  Vector3d on_a, on_b;
};

// fcl::distance's unsigned query: analytic for sphere/capsule pairs and sphere-box, libccd's GJK
// (to its 1e-6 tolerance) for capsule-box and box-box. (The signed query would send every pair
// through GJK/EPA.) Nearest points are world-frame, on a and on b.
Closest closest_points(const GeomShape& a, const GeomShape& b) {
  const fcl::CollisionObjectd object_a(geometry_of(a), transform_of(a));
  const fcl::CollisionObjectd object_b(geometry_of(b), transform_of(b));
  fcl::DistanceRequestd request(true);
  fcl::DistanceResultd result;
  fcl::distance(&object_a, &object_b, request, result);
  return {result.min_distance, result.nearest_points[0], result.nearest_points[1]};
}

// A contact from the closest points of two cores more than a rounding error apart: the normal is
// their direction, and the surfaces sit r_a and r_b along it. Exact whenever the cores' closest
// points are, with no penetration-depth solver involved.
ContactCandidate<double> swept_contact(const Closest& cores, double radius_a, double radius_b) {
  const Vector3d normal = (cores.on_b - cores.on_a) / cores.distance;
  const Vector3d surface_a = cores.on_a + radius_a * normal,
                 surface_b = cores.on_b - radius_b * normal;
  return {cores.distance - radius_a - radius_b, to_vec3(normal),
          to_vec3(0.5 * (surface_a + surface_b))};
}

// Cores closer than this (m) are treated as intersecting: their closest-point direction is noise.
constexpr double kCoreContactGap = 1e-9;

// Deep case, cores intersecting (a sphere centre inside a box or on a capsule segment, crossing
// capsule segments, a capsule segment through a box). Rare for a humanoid: it needs a
// penetration deeper than the swept radius.
ContactCandidate<double> deep_contact(const GeomShape& a, const GeomShape& b) {
  const fcl::CollisionObjectd object_a(geometry_of(a), transform_of(a));
  const fcl::CollisionObjectd object_b(geometry_of(b), transform_of(b));
  if (a.type == GeomType::Capsule && b.type == GeomType::Capsule) {
    // FCL's capsule-capsule distance is analytic and signed: its witness points are the deepest
    // points, and p_b - p_a = distance * normal in both regimes.
    const Closest full = closest_points(a, b);
    const Vector3d normal = std::abs(full.distance) > kCoreContactGap
                                ? Vector3d((full.on_b - full.on_a) / full.distance)
                                : Vector3d::UnitZ();
    return {full.distance, to_vec3(normal), to_vec3(0.5 * (full.on_a + full.on_b))};
  }
  const bool capsule_box =
      a.type == GeomType::Capsule && b.type == GeomType::Box;  // canonical order
  if (capsule_box) {
    // libccd's GJK/EPA through the signed query. Its fcl::collide path (MPR) is the fallback
    // only: on capsules MPR's normal is often tens of degrees off (see docs/collision.md).
    try {
      fcl::DistanceRequestd request(true, true);
      fcl::DistanceResultd result;
      fcl::distance(&object_a, &object_b, request, result);
      const Vector3d deepest_a = result.nearest_points[0], deepest_b = result.nearest_points[1];
      const Vector3d gap = deepest_a - deepest_b;  // a's deepest point lies along +normal from b's
      if (result.min_distance < 0.0 && gap.norm() > kCoreContactGap)
        return {result.min_distance, to_vec3(gap.normalized()),
                to_vec3(0.5 * (deepest_a + deepest_b))};
    } catch (const std::exception&) {
      // EPA gave up on this configuration (fcl::FailedAtThisConfiguration); MPR below.
    }
  }
  // A sphere centre inside the other geom: FCL's analytic routines (sphere-box handles the
  // interior case). For coincident sphere centres, or one on a capsule segment, FCL reports a zero
  // normal; any direction is then as deep as any other, so world +z (made perpendicular to the
  // capsule axis) is used, with depth r_a + r_b.
  fcl::CollisionRequestd request(1, true);
  fcl::CollisionResultd result;
  fcl::collide(&object_a, &object_b, request, result);
  Vector3d normal = Vector3d::UnitZ();
  double depth = swept_radius(a) + swept_radius(b);
  Vector3d through = to_eigen(a.position_world);  // a point on the contact line
  if (result.numContacts() > 0 && result.getContact(0).normal.norm() > 0.5) {
    normal = result.getContact(0).normal;
    depth = result.getContact(0).penetration_depth;
    if (capsule_box) through = result.getContact(0).pos;
  } else if (b.type == GeomType::Capsule) {
    const Vector3d axis = rotation_of(b).col(2);
    const Vector3d reference = std::abs(axis.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX();
    normal = (reference - reference.dot(axis) * axis).normalized();
  }
  // Midway between the supporting planes of a and b along the normal.
  const double midplane = 0.5 * (support(a, normal) - support(b, -normal));
  return {-depth, to_vec3(normal), to_vec3(through + (midplane - through.dot(normal)) * normal)};
}

std::vector<ContactCandidate<double>> collide_box_box(const GeomShape& a, const GeomShape& b,
                                                      int max_contacts) {
  const fcl::CollisionObjectd object_a(geometry_of(a), transform_of(a));
  const fcl::CollisionObjectd object_b(geometry_of(b), transform_of(b));
  fcl::CollisionRequestd request(static_cast<std::size_t>(max_contacts), true);
  fcl::CollisionResultd result;
  fcl::collide(&object_a, &object_b, request, result);
  std::vector<ContactCandidate<double>> out;
  // FCL's box-box (ODE's dBoxBox) gives up to 4 contacts of the incident face, each with its own
  // depth and a position midway between the faces, as ours.
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    out.push_back({-c.penetration_depth, to_vec3(c.normal), to_vec3(c.pos)});
  }
  if (!out.empty()) return out;
  const Closest closest = closest_points(a, b);
  Vector3d direction = closest.on_b - closest.on_a;
  if (direction.norm() <= kCoreContactGap)
    direction = to_eigen(b.position_world) - to_eigen(a.position_world);
  if (direction.norm() <= kCoreContactGap) direction = Vector3d::UnitZ();
  out.push_back({closest.distance, to_vec3(direction.normalized()),
                 to_vec3(0.5 * (closest.on_a + closest.on_b))});
  return out;
}

// At least one of a, b is a sphere or a capsule: a single contact, from the closest points of
// the cores whenever they are apart (also when the geoms penetrate by less than the swept radii,
// the common case), from a penetration query only when the cores themselves intersect.
std::vector<ContactCandidate<double>> collide_swept(const GeomShape& a, const GeomShape& b) {
  const Closest cores = closest_points(core_of(a), core_of(b));
  if (cores.distance > kCoreContactGap)
    return {swept_contact(cores, swept_radius(a), swept_radius(b))};
  return {deep_contact(a, b)};
}

}  // namespace

double bounding_radius(GeomType type, const Vec3d& size) {
  switch (type) {
    case GeomType::Plane:
      return std::numeric_limits<double>::infinity();
    case GeomType::Sphere:
      return size[0];
    case GeomType::Capsule:
      return size[0] + size[1];
    case GeomType::Box:
      return std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]);
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<ContactCandidate<double>> collide_fcl(const GeomShape& a, const GeomShape& b,
                                                  int max_contacts) {
  if (max_contacts <= 0 || (a.type == GeomType::Plane && b.type == GeomType::Plane)) return {};
  // FCL is called in one canonical order (plane < sphere < capsule < box), so each pair meets one
  // set of conventions; swapped pairs get their normals flipped back.
  const bool swap = static_cast<int>(a.type) > static_cast<int>(b.type);
  const GeomShape& first = swap ? b : a;
  const GeomShape& second = swap ? a : b;
  std::vector<ContactCandidate<double>> out;
  if (first.type == GeomType::Plane)
    out = collide_plane(first, second, max_contacts);
  else if (first.type == GeomType::Box)  // then both are boxes
    out = collide_box_box(first, second, max_contacts);
  else
    out = collide_swept(first, second);
  if (swap)
    for (ContactCandidate<double>& c : out) c.normal = -c.normal;
  return out;
}

}  // namespace mpyr::engine
