// The analytic collision kernels (engine/collision_primitives.hpp) against FCL 0.7 on 10,000
// seeded random configurations per kernel (half penetrating, half separated), the FloatPack
// instantiation against the double one lane by lane, and finiteness on degenerate inputs.
//
// FCL 0.7 conventions, read from its sources and pinned down by these comparisons:
//  - fcl::Contact::normal is a unit vector from o1 to o2; penetration_depth >= 0 is the depth.
//    So our distance = -penetration_depth and our normal = FCL's normal with our geom A as o1.
//  - fcl::Contact::pos is not one convention: the halfspace routines (sphere, capsule, box) put it
//    midway between the deepest point and the plane (ours); sphere-sphere puts it on the centre
//    line at r_a/(r_a+r_b) from centre a; sphere-capsule at q - depth*n (q the closest segment
//    point); libccd's MPR (capsule-capsule) at an average of portal points. The exact comparisons
//    below convert FCL's pos to the midpoint from FCL's own normal and depth and the input radii.
//  - fcl::Halfspace(n, d) is the solid n.x <= d, one-sided, the right model of a ground; with the
//    halfspace as o1 the normal is +n. fcl::Plane is a two-sided sheet (a sphere below it is
//    pushed down, and pos is the projected centre), so it is not used. fcl::distance cannot take a
//    halfspace (libccd's GJK has no halfspace support and crashes): separated plane cases are
//    compared by translating the geom a known amount (1 m) into the halfspace, asking FCL there,
//    and translating FCL's answer back (distance + 1 m, position + 0.5 m along the normal).
//  - fcl::distance with enable_signed_distance = false uses FCL's analytic routines for
//    sphere-sphere, sphere-capsule and capsule-capsule; nearest_points are world-frame witness
//    points on o1 and o2. For capsule-capsule that routine also reports the signed distance and
//    the deepest points when the capsules penetrate. (The signed query goes through libccd's
//    GJK/EPA and is less accurate: ~1e-6 on sphere pairs.)
//  - fcl::collide for capsule-capsule goes through libccd's MPR, not an analytic routine. MPR
//    reports the depth along the direction it converges to, not the minimum one: over the 5,000
//    penetrating configurations below its depth is off by 1.2e-3 m median (p99 9e-2, max 0.19),
//    its normal by 0.36 median (max 1.4, i.e. ~90 degrees), its pos by 7.6e-3 m median. libccd's
//    GJK/EPA (signed fcl::distance) does better: depth 3.8e-7 m median, 9e-7 p99, 1.4e-4 max;
//    normal 1.2e-3 median. Neither reaches 1e-6, so capsule-capsule is checked to 1e-6 against
//    FCL's analytic capsuleCapsuleDistance (through unsigned fcl::distance), and against MPR and
//    EPA only at what they achieve (figures printed by the test).
#include "engine/collision_primitives.hpp"

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace mpyr::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr int kConfigsPerRegime = 5000;  // penetrating and separated each: 10,000 per kernel
constexpr double kTolerance =
    1e-6;  // m for distances and positions, unit-vector difference for normals
constexpr double kShiftIntoHalfspace = 1.0;  // m

Vector3d to_eigen(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
Vec3<double> to_vec3(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Mat3<double> to_mat3(const Matrix3d& r) {
  Mat3<double> m;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) m.m[3 * row + col] = r(row, col);
  return m;
}

// ---- random configurations with the humanoid's sizes ----
class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  Vector3d point_in_cube(double half) {
    return {uniform(-half, half), uniform(-half, half), uniform(-half, half)};
  }
  Vector3d unit_vector() {
    std::normal_distribution<double> normal;
    Vector3d v;
    do v = Vector3d(normal(engine_), normal(engine_), normal(engine_));
    while (v.norm() < 1e-3);
    return v.normalized();
  }
  Vector3d point_in_ball(double radius) {
    return radius * std::cbrt(uniform(0.0, 1.0)) * unit_vector();
  }
  Matrix3d rotation() {
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(engine_), normal(engine_), normal(engine_), normal(engine_));
    q.normalize();
    return q.toRotationMatrix();
  }
  double radius() { return uniform(0.03, 0.1); }
  double half_length() { return uniform(0.0, 0.2); }

 private:
  std::mt19937_64 engine_;
};

// ---- FCL oracle: raw FCL calls, conventions converted in the tests, never our own code ----
using GeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

fcl::Transform3d pose(const Vector3d& position, const Matrix3d& rotation = Matrix3d::Identity()) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rotation;
  tf.translation() = position;
  return tf;
}

struct FclContact {
  bool hit = false;
  double depth = 0.0;
  Vector3d normal = Vector3d::Zero();
  Vector3d pos = Vector3d::Zero();
};

// The deepest contact FCL reports for (o1, o2).
FclContact fcl_collide(const GeometryPtr& g1, const fcl::Transform3d& tf1, const GeometryPtr& g2,
                       const fcl::Transform3d& tf2) {
  const fcl::CollisionObjectd o1(g1, tf1), o2(g2, tf2);
  fcl::CollisionRequestd request(8, true);
  fcl::CollisionResultd result;
  fcl::collide(&o1, &o2, request, result);
  FclContact out;
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    if (!out.hit || c.penetration_depth > out.depth) {
      out.hit = true;
      out.depth = c.penetration_depth;
      out.normal = c.normal;
      out.pos = c.pos;
    }
  }
  return out;
}

struct FclDistance {
  double distance = 0.0;
  Vector3d on_1 = Vector3d::Zero(), on_2 = Vector3d::Zero();
};

FclDistance fcl_distance(const GeometryPtr& g1, const fcl::Transform3d& tf1, const GeometryPtr& g2,
                         const fcl::Transform3d& tf2) {
  const fcl::CollisionObjectd o1(g1, tf1), o2(g2, tf2);
  fcl::DistanceRequestd request(true, false);
  fcl::DistanceResultd result;
  fcl::distance(&o1, &o2, request, result);
  return {result.min_distance, result.nearest_points[0], result.nearest_points[1]};
}

// A reference answer in our conventions, derived from FCL's output.
struct Reference {
  double distance;
  Vector3d normal;
  Vector3d position;
  bool check_normal =
      true;  // false where FCL's normal is ill-conditioned (touching witness points)
};

// Separated witness points: normal along them, position between them. The direction of two
// points 1e-9 m apart carries ~1e-7 relative rounding, so it is not compared there.
Reference from_witness_points(const FclDistance& d) {
  const Vector3d gap = d.on_2 - d.on_1;
  Reference r{d.distance, gap / d.distance, 0.5 * (d.on_1 + d.on_2)};
  r.check_normal = std::abs(d.distance) > 1e-9;
  return r;
}

// Worst disagreement seen by one comparison, printed so that the figures can be quoted.
struct ErrorLog {
  std::string label;
  double distance = 0.0, normal = 0.0, position = 0.0;
  int compared = 0, normals_skipped = 0;

  void add(const ContactCandidate<double>& ours, const Reference& ref) {
    ++compared;
    distance = std::max(distance, std::abs(ours.distance - ref.distance));
    position = std::max(position, (to_eigen(ours.position) - ref.position).norm());
    if (ref.check_normal)
      normal = std::max(normal, (to_eigen(ours.normal) - ref.normal).norm());
    else
      ++normals_skipped;
  }
  void expect_within(double distance_tolerance, double normal_tolerance,
                     double position_tolerance) const {
    std::printf(
        "[ max error ] %-44s n=%5d  distance %.3g m  normal %.3g  position %.3g m  (normal skipped "
        "%d)\n",
        label.c_str(), compared, distance, normal, position, normals_skipped);
    EXPECT_LT(distance, distance_tolerance) << label;
    EXPECT_LT(normal, normal_tolerance) << label;
    EXPECT_LT(position, position_tolerance) << label;
  }
};

// Draws configurations until `per_regime` penetrating and `per_regime` separated ones (by FCL's
// verdict) have been checked. `attempt` returns +1 / -1 for a configuration it checked as
// penetrating / separated and 0 when that regime is already full or the draw is unusable.
template <class Attempt>
void run_balanced(int per_regime, Attempt attempt) {
  int penetrating = 0, separated = 0;
  for (int draws = 0;
       (penetrating < per_regime || separated < per_regime) && draws < 100 * per_regime; ++draws) {
    const int verdict = attempt(penetrating < per_regime, separated < per_regime);
    penetrating += verdict > 0;
    separated += verdict < 0;
  }
  EXPECT_EQ(penetrating, per_regime);
  EXPECT_EQ(separated, per_regime);
}

// ---- plane pairs ----

struct RandomPlane {
  Vector3d point, normal;
  PlaneGeom<double> geom() const { return {to_vec3(point), to_vec3(normal)}; }
  GeometryPtr fcl_geometry() const {
    return std::make_shared<fcl::Halfspaced>(normal, normal.dot(point));
  }
};

RandomPlane random_plane(Sampler& s) { return {s.point_in_cube(1.0), s.unit_vector()}; }

// A point `height` above the plane (along its normal), anywhere over it.
Vector3d above(const RandomPlane& plane, Sampler& s, double height) {
  const Vector3d offset = s.point_in_cube(0.5);
  return plane.point + offset - offset.dot(plane.normal) * plane.normal + height * plane.normal;
}

// FCL's halfspace contact for a geom at `position`, in our conventions; when the geom does not
// reach the halfspace it is moved kShiftIntoHalfspace along -normal first and the answer moved
// back.
Reference halfspace_reference(const RandomPlane& plane, const GeometryPtr& geom,
                              const Vector3d& position, const Matrix3d& rotation,
                              bool* penetrating) {
  const fcl::Transform3d plane_pose = pose(Vector3d::Zero());
  FclContact c = fcl_collide(plane.fcl_geometry(), plane_pose, geom, pose(position, rotation));
  *penetrating = c.hit;
  if (c.hit) return {-c.depth, c.normal, c.pos};
  c = fcl_collide(plane.fcl_geometry(), plane_pose, geom,
                  pose(position - kShiftIntoHalfspace * plane.normal, rotation));
  EXPECT_TRUE(c.hit) << "geom more than 1 m above the plane";
  return {kShiftIntoHalfspace - c.depth, c.normal, c.pos + 0.5 * kShiftIntoHalfspace * c.normal};
}

TEST(CollisionPrimitivesVsFcl, PlaneSphere) {
  Sampler s(101);
  ErrorLog pen{"plane-sphere penetrating (fcl::collide)"},
      sep{"plane-sphere separated (collide, shifted)"};
  run_balanced(kConfigsPerRegime, [&](bool want_pen, bool want_sep) {
    const RandomPlane plane = random_plane(s);
    const double radius = s.radius();
    const Vector3d center = above(plane, s, s.uniform(-0.05, 0.25));
    bool penetrating = false;
    const Reference ref = halfspace_reference(plane, std::make_shared<fcl::Sphered>(radius), center,
                                              Matrix3d::Identity(), &penetrating);
    if (penetrating ? !want_pen : !want_sep) return 0;
    const auto ours =
        collide_plane_sphere(plane.geom(), SphereGeom<double>{to_vec3(center), radius});
    (penetrating ? pen : sep).add(ours, ref);
    return penetrating ? 1 : -1;
  });
  pen.expect_within(kTolerance, kTolerance, kTolerance);
  sep.expect_within(kTolerance, kTolerance, kTolerance);
}

TEST(CollisionPrimitivesVsFcl, PlaneCapsule) {
  Sampler s(102);
  ErrorLog pen{"plane-capsule deepest, penetrating"},
      sep{"plane-capsule deepest, separated (shifted)"};
  ErrorLog ends{"plane-capsule each end vs FCL sphere"};
  run_balanced(kConfigsPerRegime, [&](bool want_pen, bool want_sep) {
    const RandomPlane plane = random_plane(s);
    const double radius = s.radius(), half_length = s.half_length();
    const Matrix3d rotation = s.rotation();
    const Vector3d axis = rotation.col(2);  // FCL's capsule axis is its local z
    const Vector3d center = above(plane, s, s.uniform(-0.1, 0.4));
    bool penetrating = false;
    const Reference ref =
        halfspace_reference(plane, std::make_shared<fcl::Capsuled>(radius, 2.0 * half_length),
                            center, rotation, &penetrating);
    if (penetrating ? !want_pen : !want_sep) return 0;
    const auto ours = collide_plane_capsule(
        plane.geom(), CapsuleGeom<double>{to_vec3(center), to_vec3(axis), radius, half_length});
    // FCL returns the deeper end only; ours are both ends, candidate 0 at +axis.
    const auto& deepest = ours[0].distance <= ours[1].distance ? ours[0] : ours[1];
    (penetrating ? pen : sep).add(deepest, ref);
    for (int end = 0; end < 2; ++end) {
      const Vector3d end_center = center + (end == 0 ? 1.0 : -1.0) * half_length * axis;
      bool end_penetrating = false;
      ends.add(ours[end], halfspace_reference(plane, std::make_shared<fcl::Sphered>(radius),
                                              end_center, Matrix3d::Identity(), &end_penetrating));
    }
    return penetrating ? 1 : -1;
  });
  pen.expect_within(kTolerance, kTolerance, kTolerance);
  sep.expect_within(kTolerance, kTolerance, kTolerance);
  ends.expect_within(kTolerance, kTolerance, kTolerance);
}

TEST(CollisionPrimitivesVsFcl, PlaneBox) {
  Sampler s(103);
  ErrorLog pen{"plane-box deepest corner, penetrating"},
      sep{"plane-box deepest corner, separated (shifted)"};
  double worst_corner_error = 0.0, worst_corner_distance_error = 0.0;
  int wrong_face = 0;
  run_balanced(kConfigsPerRegime, [&](bool want_pen, bool want_sep) {
    const RandomPlane plane = random_plane(s);
    const Vector3d half(s.uniform(0.02, 0.15), s.uniform(0.02, 0.15), s.uniform(0.02, 0.15));
    const Matrix3d rotation = s.rotation();
    const Vector3d center = above(plane, s, s.uniform(-0.1, 0.4));
    bool penetrating = false;
    const Reference ref = halfspace_reference(
        plane, std::make_shared<fcl::Boxd>(2.0 * half.x(), 2.0 * half.y(), 2.0 * half.z()), center,
        rotation, &penetrating);
    if (penetrating ? !want_pen : !want_sep) return 0;
    const auto ours = collide_plane_box(
        plane.geom(), BoxGeom<double>{to_vec3(center), to_mat3(rotation), to_vec3(half)});
    (penetrating ? pen : sep)
        .add(ours[0], ref);  // FCL's halfspace-box contact is the deepest corner

    // The other corners, by hand: the face whose outward normal is most opposed to the plane
    // normal, and its four corners, enumerated independently of the kernel.
    int face_axis = 0;
    double face_side = 1.0, most_opposed = 2.0;
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0}) {
        const double c = side * rotation.col(axis).dot(plane.normal);
        if (c < most_opposed) most_opposed = c, face_axis = axis, face_side = side;
      }
    std::vector<Vector3d> face_corners;
    for (double u : {-1.0, 1.0})
      for (double v : {-1.0, 1.0}) {
        Vector3d local;
        local[face_axis] = face_side * half[face_axis];
        local[(face_axis + 1) % 3] = u * half[(face_axis + 1) % 3];
        local[(face_axis + 2) % 3] = v * half[(face_axis + 2) % 3];
        face_corners.push_back(center + rotation * local);
      }
    for (const auto& candidate : ours) {
      EXPECT_LT((to_eigen(candidate.normal) - plane.normal).norm(), kTolerance);
      // position is midway between the corner and the plane: corner = position + distance/2 n
      const Vector3d corner =
          to_eigen(candidate.position) + 0.5 * candidate.distance * plane.normal;
      double nearest = 1e9;
      Vector3d matched = face_corners[0];
      for (const Vector3d& c : face_corners)
        if ((c - corner).norm() < nearest) nearest = (c - corner).norm(), matched = c;
      worst_corner_error = std::max(worst_corner_error, nearest);
      worst_corner_distance_error =
          std::max(worst_corner_distance_error,
                   std::abs(candidate.distance - (matched - plane.point).dot(plane.normal)));
      wrong_face += nearest > kTolerance;
      EXPECT_LE(ours[0].distance, candidate.distance + 1e-12)
          << "candidate 0 must be the deepest corner";
    }
    return penetrating ? 1 : -1;
  });
  pen.expect_within(kTolerance, kTolerance, kTolerance);
  sep.expect_within(kTolerance, kTolerance, kTolerance);
  std::printf(
      "[ max error ] plane-box 4 corners vs hand-enumerated face corners: position %.3g m, "
      "distance %.3g m\n",
      worst_corner_error, worst_corner_distance_error);
  EXPECT_EQ(wrong_face, 0);
  EXPECT_LT(worst_corner_distance_error, kTolerance);
}

// ---- sphere and capsule pairs ----

TEST(CollisionPrimitivesVsFcl, SphereSphere) {
  Sampler s(104);
  ErrorLog pen{"sphere-sphere penetrating (fcl::collide)"},
      sep{"sphere-sphere separated (fcl::distance)"};
  run_balanced(kConfigsPerRegime, [&](bool want_pen, bool want_sep) {
    const double ra = s.radius(), rb = s.radius();
    const Vector3d ca = s.point_in_cube(1.0);
    const Vector3d cb = ca + s.uniform(0.01, ra + rb + 0.1) * s.unit_vector();
    const GeometryPtr ga = std::make_shared<fcl::Sphered>(ra),
                      gb = std::make_shared<fcl::Sphered>(rb);
    const FclContact c = fcl_collide(ga, pose(ca), gb, pose(cb));
    if (c.hit ? !want_pen : !want_sep) return 0;
    const auto ours = collide_sphere_sphere(SphereGeom<double>{to_vec3(ca), ra},
                                            SphereGeom<double>{to_vec3(cb), rb});
    if (c.hit) {
      // FCL's pos lies on the centre line r_a/(r_a+r_b) of the way from a, i.e. at
      // a + n * len * r_a/(r_a+r_b) with len = r_a + r_b - depth; the midpoint is a + n (r_a -
      // depth/2).
      const double centre_distance = ra + rb - c.depth;
      const Vector3d midpoint =
          c.pos + (ra - 0.5 * c.depth - centre_distance * ra / (ra + rb)) * c.normal;
      pen.add(ours, {-c.depth, c.normal, midpoint});
    } else {
      sep.add(ours, from_witness_points(fcl_distance(ga, pose(ca), gb, pose(cb))));
    }
    return c.hit ? 1 : -1;
  });
  pen.expect_within(kTolerance, kTolerance, kTolerance);
  sep.expect_within(kTolerance, kTolerance, kTolerance);
}

TEST(CollisionPrimitivesVsFcl, SphereCapsule) {
  Sampler s(105);
  ErrorLog pen{"sphere-capsule penetrating (fcl::collide)"},
      sep{"sphere-capsule separated (fcl::distance)"};
  run_balanced(kConfigsPerRegime, [&](bool want_pen, bool want_sep) {
    const double rs = s.radius(), rc = s.radius(), half_length = s.half_length();
    const Matrix3d rotation = s.rotation();
    const Vector3d capsule_center = s.point_in_cube(1.0);
    const Vector3d sphere_center = capsule_center + s.point_in_ball(half_length + rs + rc + 0.1);
    const GeometryPtr gs = std::make_shared<fcl::Sphered>(rs);
    const GeometryPtr gc = std::make_shared<fcl::Capsuled>(rc, 2.0 * half_length);
    const FclContact c = fcl_collide(gs, pose(sphere_center), gc, pose(capsule_center, rotation));
    if (c.hit ? !want_pen : !want_sep) return 0;
    const auto ours = collide_sphere_capsule(
        SphereGeom<double>{to_vec3(sphere_center), rs},
        CapsuleGeom<double>{to_vec3(capsule_center), to_vec3(rotation.col(2)), rc, half_length});
    if (c.hit) {
      // FCL's pos is q - depth n (q the closest segment point, n from sphere to capsule); the
      // midpoint of the sphere's deepest point q - (r_c - depth) n and the capsule's q - r_c n is
      // q - (r_c - depth/2) n, i.e. pos + (1.5 depth - r_c) n.
      pen.add(ours, {-c.depth, c.normal, c.pos + (1.5 * c.depth - rc) * c.normal});
    } else {
      sep.add(ours, from_witness_points(
                        fcl_distance(gs, pose(sphere_center), gc, pose(capsule_center, rotation))));
    }
    return c.hit ? 1 : -1;
  });
  pen.expect_within(kTolerance, kTolerance, kTolerance);
  sep.expect_within(kTolerance, kTolerance, kTolerance);
}

// Error distribution of an approximate FCL path, for the figures in the header comment.
struct Spread {
  std::vector<double> values;
  double quantile(double q) const {
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    return sorted.empty()
               ? 0.0
               : sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
  }
  void print(const char* what) const {
    std::printf("[ fcl spread ] %-34s n=%5zu  median %.2g  p90 %.2g  p99 %.2g  max %.2g\n", what,
                values.size(), quantile(0.5), quantile(0.9), quantile(0.99), quantile(1.0));
  }
};

TEST(CollisionPrimitivesVsFcl, CapsuleCapsule) {
  Sampler s(106);
  ErrorLog pen{"capsule-capsule penetrating (fcl::distance)"},
      sep{"capsule-capsule separated (fcl::distance)"};
  Spread mpr_depth, mpr_normal, mpr_position, epa_depth, epa_normal, epa_position;
  double mpr_shallowest_excess = 0.0;  // min over configurations of (MPR depth - our depth)
  double worst_separation_error = 0.0;
  run_balanced(kConfigsPerRegime, [&](bool want_pen, bool want_sep) {
    const double ra = s.radius(), rb = s.radius(), ha = s.half_length(), hb = s.half_length();
    const Matrix3d rot_a = s.rotation(), rot_b = s.rotation();
    const Vector3d ca = s.point_in_cube(1.0);
    const Vector3d cb = ca + s.point_in_ball(ha + hb + ra + rb + 0.05);
    const GeometryPtr ga = std::make_shared<fcl::Capsuled>(ra, 2.0 * ha);
    const GeometryPtr gb = std::make_shared<fcl::Capsuled>(rb, 2.0 * hb);
    const FclDistance d = fcl_distance(ga, pose(ca, rot_a), gb, pose(cb, rot_b));
    const bool penetrating = d.distance < 0.0;
    if (penetrating ? !want_pen : !want_sep) return 0;
    const auto ours =
        collide_capsule_capsule(CapsuleGeom<double>{to_vec3(ca), to_vec3(rot_a.col(2)), ra, ha},
                                CapsuleGeom<double>{to_vec3(cb), to_vec3(rot_b.col(2)), rb, hb});
    // Witness points p_a = N_a + r_a v, p_b = N_b - r_b v (v from N_a to N_b) give
    // p_b - p_a = distance * v in both regimes, so normal = (p_b - p_a) / distance.
    (penetrating ? pen : sep).add(ours, from_witness_points(d));
    if (penetrating) {
      // Our depth is a minimum translation: moving b by it (+1e-7 m) along our normal leaves the
      // capsules exactly 1e-7 m apart by FCL's measure.
      const Vector3d moved = cb + (1e-7 - ours.distance) * to_eigen(ours.normal);
      worst_separation_error = std::max(
          worst_separation_error,
          std::abs(fcl_distance(ga, pose(ca, rot_a), gb, pose(moved, rot_b)).distance - 1e-7));
      const FclContact c = fcl_collide(ga, pose(ca, rot_a), gb, pose(cb, rot_b));  // libccd MPR
      EXPECT_TRUE(c.hit);
      mpr_depth.values.push_back(std::abs(c.depth + ours.distance));
      mpr_normal.values.push_back((c.normal - to_eigen(ours.normal)).norm());
      mpr_position.values.push_back((c.pos - to_eigen(ours.position)).norm());
      mpr_shallowest_excess = std::min(mpr_shallowest_excess, c.depth + ours.distance);
      // libccd GJK/EPA, through the signed distance query: deepest points on a and on b.
      const fcl::CollisionObjectd oa(ga, pose(ca, rot_a)), ob(gb, pose(cb, rot_b));
      fcl::DistanceRequestd request(true, true);
      fcl::DistanceResultd result;
      fcl::distance(&oa, &ob, request, result);
      const Vector3d gap = result.nearest_points[0] - result.nearest_points[1];
      epa_depth.values.push_back(std::abs(result.min_distance - ours.distance));
      epa_normal.values.push_back((gap.normalized() - to_eigen(ours.normal)).norm());
      epa_position.values.push_back(
          (0.5 * (result.nearest_points[0] + result.nearest_points[1]) - to_eigen(ours.position))
              .norm());
    }
    return penetrating ? 1 : -1;
  });
  pen.expect_within(kTolerance, kTolerance, kTolerance);
  sep.expect_within(kTolerance, kTolerance, kTolerance);
  std::printf(
      "[ max error ] capsule-capsule, b moved by our depth + 1e-7 along our normal: gap - 1e-7 = "
      "%.3g m\n",
      worst_separation_error);
  EXPECT_LT(worst_separation_error, 1e-12);
  mpr_depth.print("MPR (fcl::collide) depth, m");
  mpr_normal.print("MPR (fcl::collide) normal");
  mpr_position.print("MPR (fcl::collide) pos, m");
  epa_depth.print("GJK/EPA (signed distance) depth, m");
  epa_normal.print("GJK/EPA (signed distance) normal");
  epa_position.print("GJK/EPA (signed distance) pos, m");
  // What can be asserted of MPR: it measures the depth along the direction it converged to, which
  // is never less than the minimum translation depth (ours) beyond its 1e-6 tolerance.
  EXPECT_GT(mpr_shallowest_excess, -2e-6);
  // GJK/EPA: depth agrees to ~1e-6 on 99% of configurations (its tolerance).
  EXPECT_LT(epa_depth.quantile(0.99), 2e-6);
  EXPECT_LT(epa_normal.quantile(0.99), 1e-2);
}

// ---- FloatPack against double, lane by lane ----

constexpr int kLanes = lane_width<FloatPack>;
constexpr double kFloatTolerance = 1e-4;  // m, and for unit normals

// Random values rounded to float, so that both instantiations see identical inputs.
struct LaneInputs {
  explicit LaneInputs(Sampler& s) : sampler(s) {}
  Sampler& sampler;
  double value(double lo, double hi) { return static_cast<float>(sampler.uniform(lo, hi)); }
  Vector3d round(const Vector3d& v) {
    return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
  }
};

Vec3<FloatPack> gather(const std::vector<Vector3d>& per_lane) {
  Vec3<FloatPack> v{};
  for (int i = 0; i < kLanes; ++i) {
    lane_set(v.x, i, per_lane[i].x());
    lane_set(v.y, i, per_lane[i].y());
    lane_set(v.z, i, per_lane[i].z());
  }
  return v;
}
FloatPack gather(const std::vector<double>& per_lane) {
  FloatPack v{};
  for (int i = 0; i < kLanes; ++i) lane_set(v, i, per_lane[i]);
  return v;
}

struct LaneErrors {
  std::string label;
  double distance = 0.0, normal = 0.0, position = 0.0;
  int normals_skipped = 0, compared = 0;
  // The normal of two nearly touching core points is ill-conditioned in float (rounding of
  // ~6e-8 m on metre coordinates over their separation), so it is compared only where the
  // core points (centres, segment points) are at least 1 cm apart.
  void add(const ContactCandidate<FloatPack>& f, int lane, const ContactCandidate<double>& d,
           double core_gap) {
    ++compared;
    distance = std::max(distance, std::abs(lane_get(f.distance, lane) - d.distance));
    const Vector3d fp(lane_get(f.position.x, lane), lane_get(f.position.y, lane),
                      lane_get(f.position.z, lane));
    const Vector3d fn(lane_get(f.normal.x, lane), lane_get(f.normal.y, lane),
                      lane_get(f.normal.z, lane));
    position = std::max(position, (fp - to_eigen(d.position)).norm());
    if (core_gap >= 0.01)
      normal = std::max(normal, (fn - to_eigen(d.normal)).norm());
    else
      ++normals_skipped;
  }
  void expect_within(double tolerance) const {
    std::printf(
        "[ float vs double ] %-16s n=%5d  distance %.3g m  normal %.3g  position %.3g m  (normal "
        "skipped %d)\n",
        label.c_str(), compared, distance, normal, position, normals_skipped);
    EXPECT_LT(distance, tolerance) << label;
    EXPECT_LT(normal, tolerance) << label;
    EXPECT_LT(position, tolerance) << label;
    EXPECT_LT(normals_skipped, compared / 20) << label;
  }
};

constexpr int kPackBatches = 1000;  // 16,000 lanes per kernel

TEST(CollisionPrimitivesFloatPack, AgreesWithDoubleLaneByLane) {
  Sampler s(107);
  LaneInputs in(s);
  LaneErrors plane_sphere{"plane-sphere"}, plane_capsule{"plane-capsule"}, plane_box{"plane-box"};
  LaneErrors sphere_sphere{"sphere-sphere"}, sphere_capsule{"sphere-capsule"},
      capsule_capsule{"capsule-capsule"};
  for (int batch = 0; batch < kPackBatches; ++batch) {
    std::vector<Vector3d> plane_point(kLanes), plane_normal(kLanes), ca(kLanes), cb(kLanes),
        ua(kLanes), ub(kLanes), box_half(kLanes);
    std::vector<double> ra(kLanes), rb(kLanes), ha(kLanes), hb(kLanes);
    std::vector<Matrix3d> box_rotation(kLanes);
    for (int i = 0; i < kLanes; ++i) {
      plane_point[i] = in.round(s.point_in_cube(1.0));
      plane_normal[i] = in.round(s.unit_vector());
      ca[i] = in.round(s.point_in_cube(1.0));
      ra[i] = in.value(0.03, 0.1);
      rb[i] = in.value(0.03, 0.1);
      ha[i] = in.value(0.0, 0.2);
      hb[i] = in.value(0.0, 0.2);
      cb[i] = in.round(ca[i] + s.point_in_ball(ha[i] + hb[i] + ra[i] + rb[i] + 0.05));
      ua[i] = in.round(s.unit_vector());
      ub[i] = in.round(s.unit_vector());
      box_half[i] = {in.value(0.02, 0.15), in.value(0.02, 0.15), in.value(0.02, 0.15)};
      const Matrix3d r = s.rotation();
      for (int k = 0; k < 9; ++k)
        box_rotation[i](k / 3, k % 3) = static_cast<float>(r(k / 3, k % 3));
    }
    const PlaneGeom<FloatPack> plane_f{gather(plane_point), gather(plane_normal)};
    const SphereGeom<FloatPack> sphere_a_f{gather(ca), gather(ra)},
        sphere_b_f{gather(cb), gather(rb)};
    const CapsuleGeom<FloatPack> capsule_a_f{gather(ca), gather(ua), gather(ra), gather(ha)};
    const CapsuleGeom<FloatPack> capsule_b_f{gather(cb), gather(ub), gather(rb), gather(hb)};
    BoxGeom<FloatPack> box_f{gather(ca), {}, gather(box_half)};
    for (int k = 0; k < 9; ++k)
      for (int i = 0; i < kLanes; ++i)
        lane_set(box_f.rotation.m[k], i, box_rotation[i](k / 3, k % 3));

    const auto ps_f = collide_plane_sphere(plane_f, sphere_a_f);
    const auto pc_f = collide_plane_capsule(plane_f, capsule_a_f);
    const auto pb_f = collide_plane_box(plane_f, box_f);
    const auto ss_f = collide_sphere_sphere(sphere_a_f, sphere_b_f);
    const auto sc_f = collide_sphere_capsule(sphere_a_f, capsule_b_f);
    const auto cc_f = collide_capsule_capsule(capsule_a_f, capsule_b_f);

    for (int i = 0; i < kLanes; ++i) {
      const PlaneGeom<double> plane{to_vec3(plane_point[i]), to_vec3(plane_normal[i])};
      const SphereGeom<double> sa{to_vec3(ca[i]), ra[i]}, sb{to_vec3(cb[i]), rb[i]};
      const CapsuleGeom<double> cap_a{to_vec3(ca[i]), to_vec3(ua[i]), ra[i], ha[i]};
      const CapsuleGeom<double> cap_b{to_vec3(cb[i]), to_vec3(ub[i]), rb[i], hb[i]};
      const BoxGeom<double> box{to_vec3(ca[i]), to_mat3(box_rotation[i]), to_vec3(box_half[i])};
      plane_sphere.add(ps_f, i, collide_plane_sphere(plane, sa), 1.0);
      const auto pc = collide_plane_capsule(plane, cap_a);
      for (int k = 0; k < 2; ++k) plane_capsule.add(pc_f[k], i, pc[k], 1.0);
      const auto pb = collide_plane_box(plane, box);
      for (int k = 0; k < 4; ++k) plane_box.add(pb_f[k], i, pb[k], 1.0);
      const auto ss = collide_sphere_sphere(sa, sb);
      sphere_sphere.add(ss_f, i, ss, ss.distance + ra[i] + rb[i]);
      const auto sc = collide_sphere_capsule(sa, cap_b);
      sphere_capsule.add(sc_f, i, sc, sc.distance + ra[i] + rb[i]);
      const auto cc = collide_capsule_capsule(cap_a, cap_b);
      capsule_capsule.add(cc_f, i, cc, cc.distance + ra[i] + rb[i]);
    }
  }
  for (const LaneErrors* e : {&plane_sphere, &plane_capsule, &plane_box, &sphere_sphere,
                              &sphere_capsule, &capsule_capsule})
    e->expect_within(kFloatTolerance);
}

// ---- degenerate inputs: finite, unit normals, hand-computed values where they are defined ----

template <class L>
bool finite_candidate(const ContactCandidate<L>& c) {
  bool ok = all_of(is_finite(c.distance));
  for (const L* v :
       {&c.normal.x, &c.normal.y, &c.normal.z, &c.position.x, &c.position.y, &c.position.z})
    ok = ok && all_of(is_finite(*v));
  return ok;
}

template <class L>
double worst_unit_error(const Vec3<L>& n) {
  double worst = 0.0;
  for (int i = 0; i < lane_width<L>; ++i) {
    const double x = lane_get(n.x, i), y = lane_get(n.y, i), z = lane_get(n.z, i);
    worst = std::max(worst, std::abs(std::sqrt(x * x + y * y + z * z) - 1.0));
  }
  return worst;
}

template <class L>
void expect_candidate(const ContactCandidate<L>& c, double distance, const Vector3d* normal,
                      const Vector3d* position, double tolerance, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(finite_candidate(c));
  EXPECT_LT(worst_unit_error(c.normal), tolerance);
  for (int i = 0; i < lane_width<L>; ++i) {
    EXPECT_NEAR(lane_get(c.distance, i), distance, tolerance);
    if (normal) {
      EXPECT_NEAR(lane_get(c.normal.x, i), normal->x(), tolerance);
      EXPECT_NEAR(lane_get(c.normal.y, i), normal->y(), tolerance);
      EXPECT_NEAR(lane_get(c.normal.z, i), normal->z(), tolerance);
    }
    if (position) {
      EXPECT_NEAR(lane_get(c.position.x, i), position->x(), tolerance);
      EXPECT_NEAR(lane_get(c.position.y, i), position->y(), tolerance);
      EXPECT_NEAR(lane_get(c.position.z, i), position->z(), tolerance);
    }
  }
}

template <class L>
Vec3<L> v3(double x, double y, double z) {
  return splat3<L>(x, y, z);
}

template <class L>
double component_along(const Vec3<L>& n, const Vector3d& axis, int lane) {
  return lane_get(n.x, lane) * axis.x() + lane_get(n.y, lane) * axis.y() +
         lane_get(n.z, lane) * axis.z();
}

template <class L>
void check_degenerate_cases(double tolerance) {
  const L ra = splat<L>(0.05), rb = splat<L>(0.08), zero = splat<L>(0.0), h = splat<L>(0.1);
  const Vector3d x = Vector3d::UnitX(), y = Vector3d::UnitY(), z = Vector3d::UnitZ();

  {  // coincident sphere centres: depth r_a + r_b, fallback normal +z
    const auto c = collide_sphere_sphere(SphereGeom<L>{v3<L>(0.3, 0.2, 0.1), ra},
                                         SphereGeom<L>{v3<L>(0.3, 0.2, 0.1), rb});
    const Vector3d position(0.3, 0.2, 0.1 + 0.5 * (0.05 - 0.08));
    expect_candidate(c, -0.13, &z, &position, tolerance, "coincident spheres");
  }
  {  // sphere centre on the capsule axis, inside the segment: normal perpendicular to the axis
    const auto c =
        collide_sphere_capsule(SphereGeom<L>{v3<L>(0.05, 0.0, 0.0), ra},
                               CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(1.0, 0.0, 0.0), rb, h});
    expect_candidate(c, -0.13, nullptr, nullptr, tolerance, "sphere centre on capsule axis");
    for (int i = 0; i < lane_width<L>; ++i)
      EXPECT_NEAR(component_along(c.normal, x, i), 0.0, tolerance);
  }
  {  // zero half length: a sphere pair, gap 0.3 - 0.13 along y
    const auto c = collide_sphere_capsule(
        SphereGeom<L>{v3<L>(0.0, 0.0, 0.0), ra},
        CapsuleGeom<L>{v3<L>(0.0, 0.3, 0.0), v3<L>(0.0, 0.0, 1.0), rb, zero});
    const Vector3d position(0.0, 0.15 + 0.5 * (0.05 - 0.08), 0.0);
    expect_candidate(c, 0.17, &y, &position, tolerance, "sphere vs zero-length capsule");
  }
  {  // identical capsules: depth r_a + r_b, normal perpendicular to the shared axis
    const CapsuleGeom<L> a{v3<L>(0.1, 0.2, 0.3), v3<L>(0.0, 0.0, 1.0), ra, h};
    const auto c = collide_capsule_capsule(a, CapsuleGeom<L>{a.center, a.axis, rb, h});
    expect_candidate(c, -0.13, nullptr, nullptr, tolerance, "identical capsules");
    for (int i = 0; i < lane_width<L>; ++i)
      EXPECT_NEAR(component_along(c.normal, z, i), 0.0, tolerance);
  }
  {  // axes crossing at a common centre: normal along x cross y
    const auto c =
        collide_capsule_capsule(CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(1.0, 0.0, 0.0), ra, h},
                                CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(0.0, 1.0, 0.0), rb, h});
    const Vector3d position(0.0, 0.0, 0.5 * (0.05 - 0.08));
    expect_candidate(c, -0.13, &z, &position, tolerance, "crossing capsules, common centre");
  }
  for (double direction :
       {1.0, -1.0}) {  // parallel and anti-parallel, side by side, overlap x in [-0.1, 0.2]
    const auto c = collide_capsule_capsule(
        CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(1.0, 0.0, 0.0), ra, splat<L>(0.2)},
        CapsuleGeom<L>{v3<L>(0.1, 0.1, 0.0), v3<L>(direction, 0.0, 0.0), rb, splat<L>(0.2)});
    // core points at the middle of the overlap, x = 0.05: (0.05, 0, 0) and (0.05, 0.1, 0)
    const Vector3d position(0.05, 0.05 + 0.5 * (0.05 - 0.08), 0.0);
    expect_candidate(c, 0.1 - 0.13, &y, &position, tolerance, "parallel capsules side by side");
  }
  {  // collinear, apart along the axis: core points (0.1, 0, 0) and (0.25, 0, 0)
    const auto c = collide_capsule_capsule(
        CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(1.0, 0.0, 0.0), ra, h},
        CapsuleGeom<L>{v3<L>(0.35, 0.0, 0.0), v3<L>(-1.0, 0.0, 0.0), rb, h});
    const Vector3d position(0.175 + 0.5 * (0.05 - 0.08), 0.0, 0.0);
    expect_candidate(c, 0.15 - 0.13, &x, &position, tolerance, "collinear capsules apart");
  }
  {  // collinear and overlapping: the core segments share [0, 0.1]; normal perpendicular to x
    const auto c =
        collide_capsule_capsule(CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(1.0, 0.0, 0.0), ra, h},
                                CapsuleGeom<L>{v3<L>(0.1, 0.0, 0.0), v3<L>(1.0, 0.0, 0.0), rb, h});
    expect_candidate(c, -0.13, nullptr, nullptr, tolerance, "collinear capsules overlapping");
    for (int i = 0; i < lane_width<L>; ++i) {
      EXPECT_NEAR(component_along(c.normal, x, i), 0.0, tolerance);
      EXPECT_NEAR(lane_get(c.position.x, i), 0.05, tolerance);
    }
  }
  {  // both half lengths zero and coincident centres: the coincident-sphere fallback still holds
    const auto c = collide_capsule_capsule(
        CapsuleGeom<L>{v3<L>(0.2, 0.0, 0.0), v3<L>(0.0, 0.0, 1.0), ra, zero},
        CapsuleGeom<L>{v3<L>(0.2, 0.0, 0.0), v3<L>(0.0, 0.0, 1.0), rb, zero});
    expect_candidate(c, -0.13, nullptr, nullptr, tolerance, "point capsules, coincident");
  }
  {  // a zero axis (invalid but finite input) still gives finite output
    const auto c =
        collide_capsule_capsule(CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(0.0, 0.0, 0.0), ra, h},
                                CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(0.0, 0.0, 0.0), rb, h});
    EXPECT_TRUE(finite_candidate(c)) << "zero axes";
    const auto d =
        collide_sphere_capsule(SphereGeom<L>{v3<L>(0.0, 0.0, 0.0), ra},
                               CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(0.0, 0.0, 0.0), rb, h});
    EXPECT_TRUE(finite_candidate(d)) << "zero axis, sphere";
  }
  {  // capsule lying in a plane parallel to the ground: both ends equally deep
    const PlaneGeom<L> ground{v3<L>(0.0, 0.0, 0.0), v3<L>(0.0, 0.0, 1.0)};
    const auto c = collide_plane_capsule(
        ground, CapsuleGeom<L>{v3<L>(0.0, 0.0, 0.04), v3<L>(1.0, 0.0, 0.0), ra, h});
    const Vector3d p0(0.1, 0.0, -0.005), p1(-0.1, 0.0, -0.005);
    expect_candidate(c[0], -0.01, &z, &p0, tolerance, "flat capsule, +axis end");
    expect_candidate(c[1], -0.01, &z, &p1, tolerance, "flat capsule, -axis end");
  }
  {  // axis-aligned box resting 1 cm into the ground: the bottom face's four corners, all 1 cm deep
    const PlaneGeom<L> ground{v3<L>(0.0, 0.0, 0.0), v3<L>(0.0, 0.0, 1.0)};
    BoxGeom<L> box{v3<L>(0.0, 0.0, 0.04), {}, v3<L>(0.1, 0.2, 0.05)};
    for (int k = 0; k < 9; ++k) box.rotation.m[k] = splat<L>(k % 4 == 0 ? 1.0 : 0.0);
    const auto c = collide_plane_box(ground, box);
    for (int k = 0; k < 4; ++k) {
      expect_candidate(c[k], -0.01, &z, nullptr, tolerance, "flat box");
      for (int i = 0; i < lane_width<L>; ++i) {
        EXPECT_NEAR(std::abs(lane_get(c[k].position.x, i)), 0.1, tolerance);
        EXPECT_NEAR(std::abs(lane_get(c[k].position.y, i)), 0.2, tolerance);
      }
    }
    // a tie between two faces (ground normal at 45 degrees between x and y): still four corners of
    // one face
    const Vector3d diagonal = Vector3d(1.0, 1.0, 0.0).normalized();
    const auto t = collide_plane_box(
        PlaneGeom<L>{v3<L>(0.0, 0.0, 0.0), v3<L>(diagonal.x(), diagonal.y(), 0.0)}, box);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(finite_candidate(t[k])) << "tied faces";
    // deepest corner (-0.1, -0.2, *): distance (-0.1 - 0.2)/sqrt(2)
    EXPECT_NEAR(lane_get(t[0].distance, 0), -0.3 / std::sqrt(2.0), tolerance);
  }
}

TEST(CollisionPrimitivesDegenerate, DoubleFiniteAndHandComputed) {
  check_degenerate_cases<double>(1e-12);
}
TEST(CollisionPrimitivesDegenerate, FloatPackFiniteAndHandComputed) {
  check_degenerate_cases<FloatPack>(1e-6);
}

// Random mixtures of coincident centres, parallel axes and zero sizes: output always finite.
template <class L>
void fuzz_finiteness(std::uint64_t seed) {
  Sampler s(seed);
  auto pick = [&](const Vector3d& a, const Vector3d& b) {
    return s.uniform(0.0, 1.0) < 0.3 ? a : b;
  };
  auto scalar = [&](double lo, double hi) {
    return s.uniform(0.0, 1.0) < 0.2 ? 0.0 : s.uniform(lo, hi);
  };
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vector3d ca = s.point_in_cube(1.0), ua = s.unit_vector();
    const Vector3d cb = pick(ca, ca + s.point_in_ball(0.3));
    const Vector3d ub = pick(ua, pick(-ua, s.unit_vector()));
    const L ra = splat<L>(scalar(0.0, 0.1)), rb = splat<L>(scalar(0.0, 0.1));
    const L ha = splat<L>(scalar(0.0, 0.2)), hb = splat<L>(scalar(0.0, 0.2));
    auto v = [](const Vector3d& p) { return splat3<L>(p.x(), p.y(), p.z()); };
    const CapsuleGeom<L> a{v(ca), v(ua), ra, ha}, b{v(cb), v(ub), rb, hb};
    const PlaneGeom<L> plane{v(cb), v(ub)};
    BoxGeom<L> box{v(ca), {}, {ha, hb, ra}};
    const Matrix3d r = s.uniform(0.0, 1.0) < 0.3 ? Matrix3d::Identity() : s.rotation();
    for (int k = 0; k < 9; ++k) box.rotation.m[k] = splat<L>(r(k / 3, k % 3));
    const SphereGeom<L> sa{v(ca), ra}, sb{v(cb), rb};
    std::vector<ContactCandidate<L>> all = {
        collide_capsule_capsule(a, b), collide_sphere_capsule(sa, b), collide_sphere_sphere(sa, sb),
        collide_plane_sphere(plane, sa)};
    for (const auto& c : collide_plane_capsule(plane, a)) all.push_back(c);
    for (const auto& c : collide_plane_box(plane, box)) all.push_back(c);
    for (const auto& c : all) {
      ASSERT_TRUE(finite_candidate(c)) << "trial " << trial;
      ASSERT_LT(worst_unit_error(c.normal), 1e-5) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2000 * 10);
}

TEST(CollisionPrimitivesDegenerate, FuzzedDegenerateInputsStayFinite) {
  fuzz_finiteness<double>(108);
  fuzz_finiteness<FloatPack>(109);
}

}  // namespace
}  // namespace mpyr::engine
