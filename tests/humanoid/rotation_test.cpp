// Rotation toolkit: axis rotations checked against hand-computed images of basis vectors, and the
// Euler decomposition of every axis order recomposing the same rotation (gimbal poles included).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

void expect_vec(const Vec3& a, const Vec3& b) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << "component " << i;
}

TEST(Rotation, AxisRotationsByHand) {
  expect_vec(quat_rotate(quat_from_axis_rotation(0, kHalfPi), {0, 1, 0}), {0, 0, 1});
  expect_vec(quat_rotate(quat_from_axis_rotation(1, kHalfPi), {0, 0, 1}), {1, 0, 0});
  expect_vec(quat_rotate(quat_from_axis_rotation(2, kHalfPi), {1, 0, 0}), {0, 1, 0});
  // Intrinsic x then z: Rx90 Rz90 maps x to Rx90 y = z.
  expect_vec(quat_rotate(euler_to_quat({0, 2, 1}, {kHalfPi, kHalfPi, 0}), {1, 0, 0}), {0, 0, 1});
  expect_vec(quat_rotate(quat_from_rotation_vector({0, 0, kHalfPi}), {1, 0, 0}), {0, 1, 0});
  EXPECT_NEAR(quat_angle_between(quat_identity(), quat_from_axis_rotation(1, 0.3)), 0.3, 1e-12);
  EXPECT_NEAR(quat_angle_between(quat_from_axis_rotation(1, 0.3), {-1, 0, 0, 0}), 0.3, 1e-12);
}

TEST(Rotation, EulerRoundTripEveryOrder) {
  const EulerAxes orders[6] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (const EulerAxes& axes : orders) {
    for (int trial = 0; trial < 2000; ++trial) {
      Vec3 e{angle(rng), angle(rng) / 2, angle(rng)};
      if (trial % 10 == 0) e[1] = (trial % 20 == 0 ? kHalfPi : -kHalfPi) + (trial % 3) * 1e-9;  // gimbal poles
      const Quat q = euler_to_quat(axes, e);
      const Vec3 back = quat_to_euler(axes, q);
      EXPECT_LE(quat_angle_between(q, euler_to_quat(axes, back)), 1e-9)
          << "axes " << axes[0] << axes[1] << axes[2] << " angles " << e[0] << " " << e[1] << " " << e[2];
      EXPECT_LE(std::fabs(back[1]), kHalfPi + 1e-12);
    }
  }
}

TEST(Rotation, EulerDecompositionKnownAngles) {
  // Rz(30deg) Ry(20deg) Rx(10deg) decomposes back to exactly those angles in ZYX order.
  const double d = std::numbers::pi / 180;
  const Vec3 back = quat_to_euler({2, 1, 0}, euler_to_quat({2, 1, 0}, {30 * d, 20 * d, 10 * d}));
  EXPECT_NEAR(back[0], 30 * d, 1e-12);
  EXPECT_NEAR(back[1], 20 * d, 1e-12);
  EXPECT_NEAR(back[2], 10 * d, 1e-12);
  EXPECT_FALSE(is_valid_euler_axes({0, 0, 1}));
  EXPECT_THROW(quat_to_euler({0, 0, 1}, quat_identity()), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::humanoid
