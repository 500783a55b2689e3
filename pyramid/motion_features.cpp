// Motion features: per-step values from the body frames, their means.
#include "pyramid/motion_features.hpp"

#include <algorithm>
#include <cmath>

#include "humanoid/smpl_skeleton.hpp"

namespace mpyr::pyramid {
namespace {

// SMPL joint indices (humanoid::kSmplJointNames)
constexpr int kLeftAnkle = 3, kLeftToe = 4, kRightAnkle = 7, kRightToe = 8;
constexpr int kLeftHand = 18, kRightHand = 23;

double height(const humanoid::MotionFrameBatch& bodies, int body, int env) {
  return bodies.at(bodies.body_position, 3 * body + 2, env);
}

}  // namespace

std::array<double, kFeatureCount> feature_values(const MotionFeatures& f) {
  return {f.root_speed, f.root_height, f.left_hand_height, f.right_hand_height, f.foot_contact};
}

void MotionFeatureSums::add(const humanoid::MotionFrameBatch& bodies, int env) {
  const double vx = bodies.at(bodies.body_linear_velocity, 0, env),
               vy = bodies.at(bodies.body_linear_velocity, 1, env);
  const double root = height(bodies, 0, env);
  sums_.steps += 1;
  sums_.root_speed += std::hypot(vx, vy);
  sums_.root_height += root;
  sums_.left_hand_height += height(bodies, kLeftHand, env);
  sums_.right_hand_height += height(bodies, kRightHand, env);
  const auto touches = [&](int ankle, int toe) {
    return height(bodies, ankle, env) < kAnkleContactHeight ||
           height(bodies, toe, env) < kToeContactHeight;
  };
  sums_.foot_contact += 0.5 * (touches(kLeftAnkle, kLeftToe) + touches(kRightAnkle, kRightToe));
  sums_.min_root_height = std::min(sums_.min_root_height, root);
}

MotionFeatures MotionFeatureSums::mean() const {
  MotionFeatures f = sums_;
  if (f.steps == 0) return f;
  const double n = f.steps;
  f.root_speed /= n;
  f.root_height /= n;
  f.left_hand_height /= n;
  f.right_hand_height /= n;
  f.foot_contact /= n;
  return f;
}

bool features_match(const std::array<double, kFeatureCount>& x,
                    const std::array<double, kFeatureCount>& y) {
  for (size_t f = 0; f < x.size(); ++f)
    if (!(std::fabs(x[f] - y[f]) <= kFeatureTolerances[f])) return false;
  return true;
}

double mean_body_distance(const humanoid::MotionFrameBatch& a, int env_a,
                          const humanoid::MotionFrameBatch& b, int env_b) {
  double sum = 0.0;
  for (int body = 0; body < humanoid::kSmplJointCount; ++body) {
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double d = a.at(a.body_position, 3 * body + axis, env_a) -
                       b.at(b.body_position, 3 * body + axis, env_b);
      squared += d * d;
    }
    sum += std::sqrt(squared);
  }
  return sum / humanoid::kSmplJointCount;
}

}  // namespace mpyr::pyramid
