// The FCL narrow phase (engine/collision_fcl.hpp) on hand-computed cases, box-box, box-sphere,
// box-capsule and plane pairs, each also repeated under random rigid motions of the whole scene;
// random box-sphere / box-capsule pairs against references computed here from first principles;
// and the pairs that also have analytic kernels against those kernels.
#include "engine/collision_fcl.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>
#include <vector>

namespace mpyr::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d to_eigen(const Vec3<double>& v) { return {v.x, v.y, v.z}; }
Vec3<double> to_vec3(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }

GeomShape shape(GeomType type, const Vector3d& position, const Matrix3d& rotation,
                const Vec3d& size) {
  GeomShape g;
  g.type = type;
  g.position_world = {position.x(), position.y(), position.z()};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g.rotation_world[3 * r + c] = rotation(r, c);
  g.size = size;
  return g;
}
Matrix3d rotation_of(const GeomShape& g) {
  Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = g.rotation_world[i];
  return r;
}
Matrix3d about(const Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}
// A capsule rotation whose local z (the capsule axis) is `axis`.
Matrix3d capsule_rotation(const Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis.normalized())
      .toRotationMatrix();
}

// A rigid motion of the whole scene: world = rotation * scene + translation.
struct Motion {
  Matrix3d rotation = Matrix3d::Identity();
  Vector3d translation = Vector3d::Zero();
  GeomShape apply(GeomShape g) const {
    const Vector3d p =
        rotation * Vector3d(g.position_world[0], g.position_world[1], g.position_world[2]) +
        translation;
    return shape(g.type, p, rotation * rotation_of(g), g.size);
  }
  Vector3d point(const Vector3d& p) const { return rotation * p + translation; }
  Vector3d direction(const Vector3d& d) const { return rotation * d; }
};

std::vector<Motion> motions() {
  std::mt19937_64 engine(2024);
  std::normal_distribution<double> normal;
  std::vector<Motion> out(1);  // identity first
  for (int i = 0; i < 4; ++i) {
    Eigen::Quaterniond q(normal(engine), normal(engine), normal(engine), normal(engine));
    out.push_back({q.normalized().toRotationMatrix(),
                   Vector3d(normal(engine), normal(engine), normal(engine))});
  }
  return out;
}

constexpr double kExact = 1e-9;  // FCL's analytic routines (box-box, sphere-box, halfspace), m
constexpr double kGjk = 1e-5;  // libccd GJK / EPA (capsule-box), m; measured figures printed below

void expect_vector_near(const Vector3d& actual, const Vector3d& expected, double tolerance,
                        const char* what) {
  EXPECT_LT((actual - expected).norm(), tolerance)
      << what << ": got " << actual.transpose() << ", expected " << expected.transpose();
}

// ---- box-box ----

// Two foot-sized boxes, B 1 cm into A along x: a face contact whose four contacts are the corners
// of the faces' overlap, y in [-0.035, 0.04], z in [-0.08, 0.09], on the plane x = 0.045 midway
// between A's face (x = 0.05) and B's (x = 0.04).
TEST(CollisionFcl, BoxBoxFaceOverlapGivesFourCornersOfTheOverlap) {
  for (const Motion& m : motions()) {
    const GeomShape a =
        m.apply(shape(GeomType::Box, Vector3d::Zero(), Matrix3d::Identity(), {0.05, 0.04, 0.09}));
    const GeomShape b = m.apply(shape(GeomType::Box, Vector3d(0.09, 0.005, 0.01),
                                      Matrix3d::Identity(), {0.05, 0.04, 0.09}));
    for (bool swapped : {false, true}) {
      const auto contacts = swapped ? collide_fcl(b, a, 4) : collide_fcl(a, b, 4);
      ASSERT_EQ(contacts.size(), 4u);
      std::vector<Vector3d> expected;
      for (double y : {-0.035, 0.04})
        for (double z : {-0.08, 0.09}) expected.push_back(m.point(Vector3d(0.045, y, z)));
      for (const auto& c : contacts) {
        EXPECT_NEAR(c.distance, -0.01, kExact);
        expect_vector_near(to_eigen(c.normal),
                           m.direction(Vector3d(swapped ? -1.0 : 1.0, 0.0, 0.0)), kExact, "normal");
        double nearest = 1e9;
        for (const Vector3d& e : expected)
          nearest = std::min(nearest, (to_eigen(c.position) - e).norm());
        EXPECT_LT(nearest, kExact)
            << "contact not at a corner of the overlap: " << to_eigen(c.position).transpose();
      }
    }
  }
}

TEST(CollisionFcl, BoxBoxSeparatedGivesTheGap) {
  for (const Motion& m : motions()) {
    const GeomShape a =
        m.apply(shape(GeomType::Box, Vector3d::Zero(), Matrix3d::Identity(), {0.05, 0.04, 0.09}));
    const GeomShape b = m.apply(shape(GeomType::Box, Vector3d(0.12, 0.005, 0.01),
                                      Matrix3d::Identity(), {0.05, 0.04, 0.09}));
    const auto contacts = collide_fcl(a, b, 4);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_NEAR(contacts[0].distance, 0.02, kGjk);
    expect_vector_near(to_eigen(contacts[0].normal), m.direction(Vector3d::UnitX()), kGjk,
                       "normal");
    // midway between the faces x = 0.05 and x = 0.07, anywhere over their overlap
    const Vector3d local =
        m.rotation.transpose() * (to_eigen(contacts[0].position) - m.translation);
    EXPECT_NEAR(local.x(), 0.06, kGjk);
    EXPECT_GE(local.y(), -0.035 - kGjk);
    EXPECT_LE(local.y(), 0.04 + kGjk);
    EXPECT_GE(local.z(), -0.08 - kGjk);
    EXPECT_LE(local.z(), 0.09 + kGjk);
  }
}

// B turned 45 degrees about z, its vertical edge 5 mm into A's +x face: contacts along that edge
// (x = 0.0475 midway, y = 0, |z| <= 0.05), all 5 mm deep, normal +x.
TEST(CollisionFcl, BoxBoxEdgeIntoFace) {
  const double depth = 0.005;
  for (const Motion& m : motions()) {
    const GeomShape a =
        m.apply(shape(GeomType::Box, Vector3d::Zero(), Matrix3d::Identity(), {0.05, 0.05, 0.05}));
    const GeomShape b =
        m.apply(shape(GeomType::Box, Vector3d(0.05 + 0.05 * std::sqrt(2.0) - depth, 0.0, 0.0),
                      about(Vector3d::UnitZ(), M_PI / 4), {0.05, 0.05, 0.05}));
    const auto contacts = collide_fcl(a, b, 4);
    ASSERT_GE(contacts.size(), 1u);
    for (const auto& c : contacts) {
      EXPECT_NEAR(c.distance, -depth, kExact);
      expect_vector_near(to_eigen(c.normal), m.direction(Vector3d::UnitX()), kExact, "normal");
      const Vector3d local = m.rotation.transpose() * (to_eigen(c.position) - m.translation);
      EXPECT_NEAR(local.x(), 0.05 - 0.5 * depth, kExact);
      EXPECT_NEAR(local.y(), 0.0, kExact);
      EXPECT_LE(std::abs(local.z()), 0.05 + kExact);
    }
  }
}

TEST(CollisionFcl, MaxContactsIsHonoured) {
  const GeomShape a =
      shape(GeomType::Box, Vector3d::Zero(), Matrix3d::Identity(), {0.05, 0.04, 0.09});
  const GeomShape b =
      shape(GeomType::Box, Vector3d(0.09, 0.005, 0.01), Matrix3d::Identity(), {0.05, 0.04, 0.09});
  EXPECT_LE(collide_fcl(a, b, 1).size(), 1u);
  EXPECT_LE(collide_fcl(a, b, 2).size(), 2u);
  EXPECT_TRUE(collide_fcl(a, b, 0).empty());
  const GeomShape ground =
      shape(GeomType::Plane, Vector3d::Zero(), Matrix3d::Identity(), {0, 0, 0});
  EXPECT_TRUE(collide_fcl(ground, ground, 4).empty());
}

// ---- box-sphere ----

TEST(CollisionFcl, BoxSphereHandComputed) {
  const Vec3d box_half{0.1, 0.06, 0.04};
  for (const Motion& m : motions()) {
    const GeomShape box =
        m.apply(shape(GeomType::Box, Vector3d::Zero(), Matrix3d::Identity(), box_half));
    {  // resting 1 cm into the top face
      const GeomShape sphere = m.apply(
          shape(GeomType::Sphere, Vector3d(0.03, -0.02, 0.08), Matrix3d::Identity(), {0.05, 0, 0}));
      const auto c = collide_fcl(box, sphere, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, -0.01, kExact);
      expect_vector_near(to_eigen(c[0].normal), m.direction(Vector3d::UnitZ()), kExact,
                         "top normal");
      expect_vector_near(to_eigen(c[0].position), m.point(Vector3d(0.03, -0.02, 0.035)), kExact,
                         "top position");
    }
    {  // 3 cm off a corner, along the corner's diagonal
      const Vector3d corner(0.1, 0.06, 0.04), out = Vector3d(1, 1, 1).normalized();
      const GeomShape sphere =
          m.apply(shape(GeomType::Sphere, corner + 0.08 * out, Matrix3d::Identity(), {0.05, 0, 0}));
      const auto c = collide_fcl(box, sphere, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, 0.03, kExact);
      expect_vector_near(to_eigen(c[0].normal), m.direction(out), kExact, "corner normal");
      expect_vector_near(to_eigen(c[0].position), m.point(corner + 0.015 * out), kExact,
                         "corner position");
    }
    {  // centre inside, 2 cm from the +x face: pushed out through it, 7 cm deep; swapped order
       // flips n
      const GeomShape sphere = m.apply(
          shape(GeomType::Sphere, Vector3d(0.08, 0.0, 0.0), Matrix3d::Identity(), {0.05, 0, 0}));
      for (bool swapped : {false, true}) {
        const auto c = swapped ? collide_fcl(sphere, box, 4) : collide_fcl(box, sphere, 4);
        ASSERT_EQ(c.size(), 1u);
        EXPECT_NEAR(c[0].distance, -0.07, kExact);
        expect_vector_near(to_eigen(c[0].normal),
                           m.direction((swapped ? -1.0 : 1.0) * Vector3d::UnitX()), kExact,
                           "inside normal");
        // midway between the face (x = 0.1) and the sphere's far side (x = 0.03)
        expect_vector_near(to_eigen(c[0].position), m.point(Vector3d(0.065, 0.0, 0.0)), kExact,
                           "inside position");
      }
    }
  }
}

// ---- box-capsule ----

TEST(CollisionFcl, BoxCapsuleHandComputed) {
  const Vec3d box_half{0.1, 0.06, 0.04};
  for (const Motion& m : motions()) {
    const GeomShape box =
        m.apply(shape(GeomType::Box, Vector3d::Zero(), Matrix3d::Identity(), box_half));
    {  // lying along x on the top face, 8 mm deep: anywhere along the line of contact
      const GeomShape capsule =
          m.apply(shape(GeomType::Capsule, Vector3d(0.01, 0.0, 0.062),
                        capsule_rotation(Vector3d::UnitX()), {0.03, 0.05, 0}));
      const auto c = collide_fcl(box, capsule, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, -0.008, kGjk);
      expect_vector_near(to_eigen(c[0].normal), m.direction(Vector3d::UnitZ()), kGjk,
                         "lying normal");
      const Vector3d local = m.rotation.transpose() * (to_eigen(c[0].position) - m.translation);
      EXPECT_NEAR(local.z(), 0.036, kGjk);
      EXPECT_NEAR(local.y(), 0.0, kGjk);
      EXPECT_GE(local.x(), -0.04 - kGjk);
      EXPECT_LE(local.x(), 0.06 + kGjk);
    }
    {  // standing on the top face, 1 cm deep; swapped order flips the normal
      const GeomShape capsule =
          m.apply(shape(GeomType::Capsule, Vector3d(0.02, 0.01, 0.11),
                        capsule_rotation(Vector3d::UnitZ()), {0.03, 0.05, 0}));
      for (bool swapped : {false, true}) {
        const auto c = swapped ? collide_fcl(capsule, box, 4) : collide_fcl(box, capsule, 4);
        ASSERT_EQ(c.size(), 1u);
        EXPECT_NEAR(c[0].distance, -0.01, kGjk);
        expect_vector_near(to_eigen(c[0].normal),
                           m.direction((swapped ? -1.0 : 1.0) * Vector3d::UnitZ()), kGjk,
                           "standing normal");
        expect_vector_near(to_eigen(c[0].position), m.point(Vector3d(0.02, 0.01, 0.035)), kGjk,
                           "standing position");
      }
    }
    {  // parallel to the top +x edge (along y), 2 cm off it diagonally
      const Vector3d out = Vector3d(1, 0, 1).normalized();
      const GeomShape capsule =
          m.apply(shape(GeomType::Capsule, Vector3d(0.1, 0.0, 0.04) + 0.05 * out,
                        capsule_rotation(Vector3d::UnitY()), {0.03, 0.05, 0}));
      const auto c = collide_fcl(box, capsule, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, 0.02, kGjk);
      expect_vector_near(to_eigen(c[0].normal), m.direction(out), kGjk, "edge normal");
      const Vector3d local = m.rotation.transpose() * (to_eigen(c[0].position) - m.translation);
      expect_vector_near(Vector3d(local.x(), 0.0, local.z()), Vector3d(0.1, 0.0, 0.04) + 0.01 * out,
                         kGjk, "edge position");
      EXPECT_LE(std::abs(local.y()), 0.05 + kGjk);
    }
    {  // segment through the box (deep, its core inside): 4 cm up is the shortest way out
      const GeomShape capsule = m.apply(shape(GeomType::Capsule, Vector3d(0.0, 0.0, 0.03),
                                              capsule_rotation(Vector3d::UnitX()), {0.03, 0.2, 0}));
      const auto c = collide_fcl(box, capsule, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, -0.04, kGjk);
      expect_vector_near(to_eigen(c[0].normal), m.direction(Vector3d::UnitZ()), 1e-3,
                         "deep normal");
      const Vector3d local = m.rotation.transpose() * (to_eigen(c[0].position) - m.translation);
      EXPECT_NEAR(local.z(), 0.02, kGjk);  // midway between the top face and the capsule's bottom
    }
  }
}

// ---- plane pairs ----

TEST(CollisionFcl, PlanePairsHandComputed) {
  for (const Motion& m : motions()) {
    const GeomShape ground =
        m.apply(shape(GeomType::Plane, Vector3d::Zero(), Matrix3d::Identity(), {0, 0, 0}));
    const Vector3d up = m.direction(Vector3d::UnitZ());
    {  // box tilted 30 degrees about x, lowest edge 5 mm below the ground
      const double angle = M_PI / 6;
      const double reach = 0.04 * std::sin(angle) + 0.09 * std::cos(angle);
      const GeomShape box = m.apply(shape(GeomType::Box, Vector3d(0.1, 0.2, reach - 0.005),
                                          about(Vector3d::UnitX(), angle), {0.05, 0.04, 0.09}));
      for (bool swapped : {false, true}) {
        const auto c = swapped ? collide_fcl(box, ground, 4) : collide_fcl(ground, box, 4);
        ASSERT_EQ(c.size(), 1u);
        EXPECT_NEAR(c[0].distance, -0.005, kExact);
        expect_vector_near(to_eigen(c[0].normal), swapped ? Vector3d(-up) : up, kExact,
                           "box normal");
        const Vector3d local = m.rotation.transpose() * (to_eigen(c[0].position) - m.translation);
        EXPECT_NEAR(local.z(), -0.0025, kExact);
        EXPECT_NEAR(std::abs(local.x() - 0.1), 0.05, kExact);  // one of the two lowest corners
      }
      // lifted 1.5 cm: separated by 1 cm, reported at the lowest corner
      GeomShape lifted = box;
      for (int k = 0; k < 3; ++k) lifted.position_world[k] += 0.015 * up[k];
      const auto c = collide_fcl(ground, lifted, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, 0.01, kExact);
      expect_vector_near(to_eigen(c[0].normal), up, kExact, "lifted box normal");
    }
    {  // sphere 2 cm deep and capsule tilted with its lower end 1 cm deep
      const GeomShape sphere = m.apply(
          shape(GeomType::Sphere, Vector3d(0.3, 0.0, 0.03), Matrix3d::Identity(), {0.05, 0, 0}));
      auto c = collide_fcl(ground, sphere, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, -0.02, kExact);
      expect_vector_near(to_eigen(c[0].position), m.point(Vector3d(0.3, 0.0, -0.01)), kExact,
                         "sphere position");
      const Vector3d axis = Vector3d(1, 0, 1).normalized();
      const GeomShape capsule =
          m.apply(shape(GeomType::Capsule, Vector3d(0.0, 0.0, 0.1 * axis.z() + 0.02),
                        capsule_rotation(axis), {0.03, 0.1, 0}));
      c = collide_fcl(ground, capsule, 4);
      ASSERT_EQ(c.size(), 1u);
      EXPECT_NEAR(c[0].distance, -0.01, kExact);
      expect_vector_near(to_eigen(c[0].position), m.point(Vector3d(-0.1 * axis.x(), 0.0, -0.005)),
                         kExact, "capsule position");
    }
  }
}

TEST(CollisionFcl, BoundingRadiusContainsTheGeom) {
  EXPECT_DOUBLE_EQ(bounding_radius(GeomType::Sphere, {0.07, 0, 0}), 0.07);
  EXPECT_DOUBLE_EQ(bounding_radius(GeomType::Capsule, {0.05, 0.2, 0}), 0.25);
  EXPECT_DOUBLE_EQ(bounding_radius(GeomType::Box, {0.03, 0.04, 0.12}), 0.13);
  EXPECT_TRUE(std::isinf(bounding_radius(GeomType::Plane, {1, 1, 0})));
}

// ---- random pairs against first-principles references ----

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  Vector3d unit_vector() {
    std::normal_distribution<double> n;
    return Vector3d(n(engine_), n(engine_), n(engine_)).normalized();
  }
  Matrix3d rotation() {
    std::normal_distribution<double> n;
    return Eigen::Quaterniond(n(engine_), n(engine_), n(engine_), n(engine_))
        .normalized()
        .toRotationMatrix();
  }
  Vector3d point_in_cube(double half) {
    return {uniform(-half, half), uniform(-half, half), uniform(-half, half)};
  }

 private:
  std::mt19937_64 engine_;
};

// Closest point of a box to a point outside it: clamp in the box frame.
Vector3d closest_on_box(const Vector3d& center, const Matrix3d& rotation, const Vector3d& half,
                        const Vector3d& p) {
  const Vector3d local = rotation.transpose() * (p - center);
  return center + rotation * local.cwiseMax(-half).cwiseMin(half);
}

// Sphere (and capsule) pairs with a box whose core stays outside the box: the reference contact
// runs from the box's closest point to the core's closest point. For the capsule the core point
// minimises the point-box distance over the segment, a convex function of the segment
// parameter, found by ternary search to ~1e-15 m.
TEST(CollisionFcl, RandomBoxSphereAndBoxCapsuleAgainstClampReference) {
  Sampler s(31);
  double sphere_distance = 0, sphere_normal = 0, sphere_position = 0;
  double capsule_distance = 0, capsule_normal = 0, capsule_midplane = 0;
  int spheres = 0, capsules = 0, capsule_penetrating = 0;
  while (spheres < 5000 || capsules < 5000) {
    const Vector3d half(s.uniform(0.02, 0.15), s.uniform(0.02, 0.15), s.uniform(0.02, 0.15));
    const Matrix3d box_rotation = s.rotation();
    const Vector3d box_center = s.point_in_cube(1.0);
    const GeomShape box =
        shape(GeomType::Box, box_center, box_rotation, {half.x(), half.y(), half.z()});
    const double radius = s.uniform(0.03, 0.1), half_length = s.uniform(0.0, 0.2);
    // Anywhere in the box grown by the capsule's extent and 2 cm: many cores end inside (skipped
    // below), many penetrate by less than the radius, many are apart.
    const Vector3d reach = half + Vector3d::Constant(half_length + radius + 0.02);
    const Vector3d center = box_center + box_rotation * Vector3d(s.uniform(-1, 1) * reach.x(),
                                                                 s.uniform(-1, 1) * reach.y(),
                                                                 s.uniform(-1, 1) * reach.z());
    const Vector3d axis = s.unit_vector();

    auto point_box_distance = [&](double t) {
      const Vector3d p = center + t * axis;
      return (p - closest_on_box(box_center, box_rotation, half, p)).norm();
    };
    double lo = -half_length, hi = half_length;
    for (int k = 0; k < 200; ++k) {
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (point_box_distance(m1) < point_box_distance(m2))
        hi = m2;
      else
        lo = m1;
    }
    const Vector3d core = center + 0.5 * (lo + hi) * axis;
    const Vector3d on_box = closest_on_box(box_center, box_rotation, half, core);
    const double core_gap = (core - on_box).norm();
    if (core_gap < 1e-3) continue;  // core inside or grazing the box: not this reference's case
    const Vector3d normal = (core - on_box) / core_gap;
    const double distance = core_gap - radius;
    const Vector3d position = on_box + 0.5 * distance * normal;

    if (spheres < 5000 && half_length < 0.1) {  // a sphere at the segment's centre
      const Vector3d on_box_c = closest_on_box(box_center, box_rotation, half, center);
      const double gap_c = (center - on_box_c).norm();
      if (gap_c < 1e-3) continue;
      const Vector3d n_c = (center - on_box_c) / gap_c;
      const auto c = collide_fcl(
          box, shape(GeomType::Sphere, center, Matrix3d::Identity(), {radius, 0, 0}), 4);
      ASSERT_EQ(c.size(), 1u);
      sphere_distance = std::max(sphere_distance, std::abs(c[0].distance - (gap_c - radius)));
      sphere_normal = std::max(sphere_normal, (to_eigen(c[0].normal) - n_c).norm());
      sphere_position =
          std::max(sphere_position,
                   (to_eigen(c[0].position) - (on_box_c + 0.5 * (gap_c - radius) * n_c)).norm());
      ++spheres;
    } else if (capsules < 5000) {
      const auto c = collide_fcl(
          box, shape(GeomType::Capsule, center, capsule_rotation(axis), {radius, half_length, 0}),
          4);
      ASSERT_EQ(c.size(), 1u);
      capsule_distance = std::max(capsule_distance, std::abs(c[0].distance - distance));
      capsule_normal = std::max(capsule_normal, (to_eigen(c[0].normal) - normal).norm());
      // The contact point slides freely along a face-parallel capsule, so only its height along
      // the normal is compared.
      capsule_midplane =
          std::max(capsule_midplane, std::abs((to_eigen(c[0].position) - position).dot(normal)));
      capsule_penetrating += distance < 0.0;
      ++capsules;
    }
  }
  std::printf("[ max error ] box-sphere  n=%d  distance %.3g m  normal %.3g  position %.3g m\n",
              spheres, sphere_distance, sphere_normal, sphere_position);
  std::printf(
      "[ max error ] box-capsule n=%d (%d penetrating)  distance %.3g m  normal %.3g  height along "
      "normal %.3g m\n",
      capsules, capsule_penetrating, capsule_distance, capsule_normal, capsule_midplane);
  EXPECT_LT(sphere_distance, kExact);
  EXPECT_LT(sphere_normal, kExact);
  EXPECT_LT(sphere_position, kExact);
  EXPECT_LT(capsule_distance, kGjk);
  EXPECT_LT(capsule_normal, 1e-3);
  EXPECT_LT(capsule_midplane, kGjk);
  EXPECT_GT(capsule_penetrating, 500);
}

// Pairs with analytic kernels (themselves checked against raw FCL in collision_primitives_test):
// collide_fcl's conversions must give the same candidates, including for the deepest plane ones.
TEST(CollisionFcl, AgreesWithAnalyticKernels) {
  Sampler s(32);
  double worst = 0.0;
  auto compare = [&](const ContactCandidate<double>& fcl,
                     const ContactCandidate<double>& analytic) {
    worst = std::max({worst, std::abs(fcl.distance - analytic.distance),
                      (to_eigen(fcl.normal) - to_eigen(analytic.normal)).norm(),
                      (to_eigen(fcl.position) - to_eigen(analytic.position)).norm()});
  };
  for (int trial = 0; trial < 5000; ++trial) {
    const double ra = s.uniform(0.03, 0.1), rb = s.uniform(0.03, 0.1);
    const double ha = s.uniform(0.0, 0.2), hb = s.uniform(0.0, 0.2);
    const Matrix3d rot_a = s.rotation(), rot_b = s.rotation();
    const Vector3d ca = s.point_in_cube(1.0);
    const Vector3d cb = ca + s.uniform(0.0, ha + hb + ra + rb + 0.05) * s.unit_vector();
    const GeomShape sphere_a = shape(GeomType::Sphere, ca, rot_a, {ra, 0, 0});
    const GeomShape sphere_b = shape(GeomType::Sphere, cb, rot_b, {rb, 0, 0});
    const GeomShape capsule_a = shape(GeomType::Capsule, ca, rot_a, {ra, ha, 0});
    const GeomShape capsule_b = shape(GeomType::Capsule, cb, rot_b, {rb, hb, 0});
    const SphereGeom<double> sa{to_vec3(ca), ra}, sb{to_vec3(cb), rb};
    const CapsuleGeom<double> cap_a{to_vec3(ca), to_vec3(rot_a.col(2)), ra, ha};
    const CapsuleGeom<double> cap_b{to_vec3(cb), to_vec3(rot_b.col(2)), rb, hb};
    compare(collide_fcl(sphere_a, sphere_b, 4).at(0), collide_sphere_sphere(sa, sb));
    compare(collide_fcl(sphere_a, capsule_b, 4).at(0), collide_sphere_capsule(sa, cap_b));
    compare(collide_fcl(capsule_a, capsule_b, 4).at(0), collide_capsule_capsule(cap_a, cap_b));

    const GeomShape ground = shape(GeomType::Plane, cb, rot_b, {0, 0, 0});
    const PlaneGeom<double> plane{to_vec3(cb), to_vec3(rot_b.col(2))};
    compare(collide_fcl(ground, sphere_a, 4).at(0), collide_plane_sphere(plane, sa));
    const auto ends = collide_plane_capsule(plane, cap_a);
    compare(collide_fcl(ground, capsule_a, 4).at(0),
            ends[0].distance <= ends[1].distance ? ends[0] : ends[1]);
    const Vector3d half(ra, ha + 0.01, rb);
    const GeomShape box = shape(GeomType::Box, ca, rot_a, {half.x(), half.y(), half.z()});
    Mat3<double> box_rotation;
    for (int k = 0; k < 9; ++k) box_rotation.m[k] = box.rotation_world[k];
    compare(collide_fcl(ground, box, 4).at(0),
            collide_plane_box(plane, BoxGeom<double>{to_vec3(ca), box_rotation, to_vec3(half)})[0]);
  }
  std::printf("[ max error ] collide_fcl vs analytic kernels, 6 pair types x 5000: %.3g\n", worst);
  EXPECT_LT(worst, 1e-6);
}

// Coincident or on-core centres: FCL has no direction there; collide_fcl must still answer.
TEST(CollisionFcl, DeepDegenerateCasesAreFinite) {
  const GeomShape sphere =
      shape(GeomType::Sphere, Vector3d(0.1, 0.2, 0.3), Matrix3d::Identity(), {0.05, 0, 0});
  const GeomShape capsule = shape(GeomType::Capsule, Vector3d(0.1, 0.2, 0.3),
                                  capsule_rotation(Vector3d(1, 1, 0)), {0.04, 0.1, 0});
  const GeomShape box =
      shape(GeomType::Box, Vector3d(0.1, 0.2, 0.3), Matrix3d::Identity(), {0.05, 0.06, 0.07});
  for (const auto& [a, b, depth] :
       {std::tuple{sphere, sphere, 0.1}, std::tuple{sphere, capsule, 0.09},
        std::tuple{capsule, capsule, 0.08}, std::tuple{sphere, box, 0.1}}) {
    const auto c = collide_fcl(a, b, 4);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].distance, -depth, 1e-9);
    EXPECT_NEAR(to_eigen(c[0].normal).norm(), 1.0, 1e-12);
    EXPECT_TRUE(std::isfinite(to_eigen(c[0].position).norm()));
  }
  const auto c = collide_fcl(capsule, box, 4);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_LT(c[0].distance, 0.0);
  EXPECT_NEAR(to_eigen(c[0].normal).norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace mpyr::engine
