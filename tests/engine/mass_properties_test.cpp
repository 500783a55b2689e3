// Geom and body mass properties: hand-computed textbook cases for sphere and box, MuJoCo 2.2.2
// (mj_loadXML of generated models) for the capsule's hemisphere terms on random sizes, and the
// parallel-axis sum of a body.
#include "engine/mass_properties.hpp"
#include "tests/support/temp_files.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

namespace mpyr::engine {
namespace {

constexpr double pi = std::numbers::pi;

TEST(MassProperties, SolidSphere) {
  const double radius = 0.3, density = 1200.0;
  const double volume = geom_volume(GeomType::Sphere, {radius, 0, 0});
  EXPECT_NEAR(volume, 4.0 / 3.0 * pi * 0.027, 1e-16);
  const double mass = density * volume;
  const Vec3d inertia = geom_principal_inertia(GeomType::Sphere, {radius, 0, 0}, mass);
  for (double moment : inertia) EXPECT_NEAR(moment, 0.4 * mass * radius * radius, 1e-14);
}

TEST(MassProperties, BoxWithHalfSizes) {
  const Vec3d half{0.1, 0.2, 0.4};
  EXPECT_NEAR(geom_volume(GeomType::Box, half), 0.2 * 0.4 * 0.8, 1e-16);
  const double mass = 7.0;
  const Vec3d inertia = geom_principal_inertia(GeomType::Box, half, mass);
  // m (b^2 + c^2) / 3 with half sizes = m (B^2 + C^2) / 12 with full sizes.
  EXPECT_NEAR(inertia[0], mass * (0.4 * 0.4 + 0.8 * 0.8) / 12.0, 1e-14);
  EXPECT_NEAR(inertia[1], mass * (0.2 * 0.2 + 0.8 * 0.8) / 12.0, 1e-14);
  EXPECT_NEAR(inertia[2], mass * (0.2 * 0.2 + 0.4 * 0.4) / 12.0, 1e-14);
}

TEST(MassProperties, CapsuleVolumeIsCylinderPlusSphere) {
  const double r = 0.05, half_length = 0.2;
  EXPECT_NEAR(geom_volume(GeomType::Capsule, {r, half_length, 0}),
              pi * r * r * 2 * half_length + 4.0 / 3.0 * pi * r * r * r, 1e-16);
  // A capsule's axial moment is that of a cylinder plus a sphere of the same radius.
  const double mass = 3.0;
  const Vec3d inertia = geom_principal_inertia(GeomType::Capsule, {r, half_length, 0}, mass);
  const double sphere_mass = mass * (4.0 / 3.0 * r) / (4.0 / 3.0 * r + 2 * half_length);
  EXPECT_NEAR(inertia[2], (mass - sphere_mass) * r * r / 2 + 0.4 * sphere_mass * r * r, 1e-15);
  EXPECT_EQ(inertia[0], inertia[1]);
}

// The transverse moment carries MuJoCo's own hemisphere offset term; MuJoCo is the reference.
TEST(MassProperties, CapsuleMatchesMuJoCoOnRandomSizes) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> radius(0.005, 0.3), half_length(0.001, 0.6),
      density(50.0, 5000.0);
  constexpr int kCases = 64;
  std::vector<Vec3d> sizes;
  std::vector<double> densities;
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco><worldbody>\n";
  for (int i = 0; i < kCases; ++i) {
    sizes.push_back({radius(rng), half_length(rng), 0});
    densities.push_back(density(rng));
    xml << "<body><geom type=\"capsule\" size=\"" << sizes[i][0] << " " << sizes[i][1]
        << "\" density=\"" << densities[i] << "\"/></body>\n";
  }
  xml << "</worldbody></mujoco>\n";
  const std::string path = mpyr::testing::temp_path("mpyr_mass_properties_test", "capsules.xml");
  std::ofstream(path) << xml.str();
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  double worst = 0.0;
  for (int i = 0; i < kCases; ++i) {
    const int body = i + 1;
    const double mass = densities[i] * geom_volume(GeomType::Capsule, sizes[i]);
    EXPECT_NEAR(mass, m->body_mass[body], 1e-13 * mass);
    const Vec3d ours = geom_principal_inertia(GeomType::Capsule, sizes[i], mass);
    // Rebuild MuJoCo's inertia in the geom frame (its principal axes may come in another order).
    mjtNum rotation[9];
    mju_quat2Mat(rotation, m->body_iquat + 4 * body);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        double full = 0.0;
        for (int k = 0; k < 3; ++k)
          full += rotation[3 * r + k] * m->body_inertia[3 * body + k] * rotation[3 * c + k];
        const double expected = r == c ? ours[r] : 0.0;
        const double error = std::fabs(full - expected) / ours[0];
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-12) << "case " << i << " entry " << r << c;
      }
  }
  std::cout << "capsule inertia, max relative error vs MuJoCo: " << worst << "\n";
  mj_deleteModel(m);
}

TEST(MassProperties, QuatFromZToIsTheMinimalRotation) {
  const Quatd identity = quat_from_z_to({0, 0, 2});
  EXPECT_NEAR(identity[0], 1.0, 1e-15);
  const Quatd flip = quat_from_z_to({0, 0, -1});  // half a turn about +x
  EXPECT_NEAR(flip[0], 0.0, 1e-15);
  EXPECT_NEAR(flip[1], 1.0, 1e-15);
  const Quatd to_x = quat_from_z_to({3, 0, 0});  // a quarter turn about +y
  EXPECT_NEAR(to_x[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(to_x[2], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(to_x[1], 0.0, 1e-15);
  EXPECT_NEAR(to_x[3], 0.0, 1e-15);
}

TEST(MassProperties, FromtoFrame) {
  const FromtoFrame f = fromto_frame({0, 0, 1, 0, 0, -1});
  EXPECT_EQ(f.half_length, 1.0);
  EXPECT_EQ(f.pos, (Vec3d{0, 0, 0}));
  EXPECT_NEAR(f.quat[0], 1.0, 1e-15);  // MuJoCo's z runs from the second point to the first
}

TEST(MassProperties, ParallelAxisSum) {
  // Two equal spheres at x = +-d: centre at 0, extra m d^2 each about y and z, none about x.
  const double m = 2.0, r = 0.1, d = 0.5;
  const double own = 0.4 * m * r * r;
  const BodyMassProperties body =
      combine_mass_elements({MassElement{m, {d, 0, 0}, {1, 0, 0, 0}, {own, own, own}},
                             MassElement{m, {-d, 0, 0}, {1, 0, 0, 0}, {own, own, own}}});
  EXPECT_EQ(body.mass, 2 * m);
  EXPECT_NEAR(body.com[0], 0.0, 1e-16);
  EXPECT_NEAR(body.inertia[0], 2 * own, 1e-15);
  EXPECT_NEAR(body.inertia[4], 2 * (own + m * d * d), 1e-15);
  EXPECT_NEAR(body.inertia[8], 2 * (own + m * d * d), 1e-15);
  EXPECT_NEAR(body.inertia[1], 0.0, 1e-16);

  // Unequal masses off-axis: com and a product of inertia, by hand.
  const BodyMassProperties skew =
      combine_mass_elements({MassElement{1.0, {1, 1, 0}, {1, 0, 0, 0}, {0, 0, 0}},
                             MassElement{3.0, {-1, -1, 0}, {1, 0, 0, 0}, {0, 0, 0}}});
  EXPECT_NEAR(skew.com[0], -0.5, 1e-15);
  EXPECT_NEAR(skew.com[1], -0.5, 1e-15);
  // Point masses at (1.5, 1.5) and (-0.5, -0.5) from the com: Ixy = -sum m x y = -(2.25 + 0.75).
  EXPECT_NEAR(skew.inertia[1], -3.0, 1e-14);
  EXPECT_NEAR(skew.inertia[8], 1.0 * 4.5 + 3.0 * 0.5, 1e-14);
}

TEST(MassProperties, RotatedBoxInertia) {
  // A box turned a quarter turn about z swaps its x and y moments.
  const Vec3d principal{1.0, 2.0, 3.0};
  const Mat3d turned = rotate_principal_inertia({std::sqrt(0.5), 0, 0, std::sqrt(0.5)}, principal);
  EXPECT_NEAR(turned[0], 2.0, 1e-15);
  EXPECT_NEAR(turned[4], 1.0, 1e-15);
  EXPECT_NEAR(turned[8], 3.0, 1e-15);
  EXPECT_NEAR(turned[1], 0.0, 1e-15);
}

TEST(MassProperties, MasslessBodies) {
  const BodyMassProperties one =
      combine_mass_elements({MassElement{0.0, {1, 2, 3}, {1, 0, 0, 0}, {0, 0, 0}}});
  EXPECT_EQ(one.com, (Vec3d{1, 2, 3}));  // like MuJoCo: a lone geom keeps its centre
  EXPECT_THROW(combine_mass_elements({MassElement{0.0, {1, 2, 3}, {1, 0, 0, 0}, {0, 0, 0}},
                                      MassElement{0.0, {0, 2, 3}, {1, 0, 0, 0}, {0, 0, 0}}}),
               std::domain_error);
}

}  // namespace
}  // namespace mpyr::engine
