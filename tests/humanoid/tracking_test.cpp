// Tracking terms against hand-computed cases: identical states give reward 1 and zero differences,
// known offsets give known rewards and terminations, proprioception of a turned root, heading
// invariance under a world rotation about z, and engine state <-> reference round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/step.hpp"
#include "humanoid/body_state.hpp"
#include "humanoid/motion_set_file.hpp"
#include "humanoid/tracking.hpp"
#include "motion_fixtures.hpp"

namespace mpyr::humanoid {
namespace {

using testing::humanoid_model;

const MotionLibrary& bundled() {
  static const MotionLibrary library(load_motion_set(std::string(MPYR_SOURCE_DIR) + "/data/motions/cmu.motionset"), humanoid_model());
  return library;
}

MotionFrameBatch sample(int clip, double time) {
  MotionFrameBatch out;
  bundled().sample(std::vector<int>{clip}, std::vector<double>{time}, out);
  return out;
}

float reward_of(const MotionFrameBatch& a, const MotionFrameBatch& b, std::uint8_t* terminated = nullptr) {
  std::vector<float> reward(1);
  std::vector<std::uint8_t> done(1);
  tracking_reward(a, b, reward, done);
  if (terminated) *terminated = done[0];
  return reward[0];
}

TEST(Tracking, Sizes) {
  EXPECT_EQ(kProprioceptionSize, 358);
  EXPECT_EQ(kReferenceObservationSize, 576);
}

TEST(Tracking, IdenticalStatesGiveRewardOneAndZeroDifferences) {
  const MotionFrameBatch a = sample(0, 1.0);
  std::uint8_t done = 9;
  EXPECT_FLOAT_EQ(reward_of(a, a, &done), 1.0f);
  EXPECT_EQ(done, 0);
  std::vector<float> obs(kReferenceObservationSize);
  reference_observation(a, a, obs);
  for (int i = 0; i < 24 * 3; ++i) EXPECT_EQ(obs[static_cast<std::size_t>(i)], 0.0f);
  // The rotation difference of identical rotations is the identity: tangent (1,0,0), normal (0,0,1).
  for (int b = 0; b < 24; ++b) {
    const float* d = &obs[static_cast<std::size_t>(72 + 6 * b)];
    EXPECT_NEAR(d[0], 1.0f, 1e-6);
    EXPECT_NEAR(d[5], 1.0f, 1e-6);
    EXPECT_NEAR(d[1] * d[1] + d[2] * d[2] + d[3] * d[3] + d[4] * d[4], 0.0f, 1e-10);
  }
}

TEST(Tracking, KnownOffsetsGiveKnownRewards) {
  const MotionFrameBatch ref = sample(0, 1.0);
  MotionFrameBatch sim = ref;
  for (int b = 0; b < 24; ++b) sim.at(sim.body_position, 3 * b, 0) += 0.1;  // e_pos = 0.01 m^2
  std::uint8_t done = 9;
  EXPECT_NEAR(reward_of(sim, ref, &done), 0.5 * std::exp(-1.0) + 0.5, 1e-6);
  EXPECT_EQ(done, 0);
  sim = ref;
  sim.at(sim.body_position, 3 * 13 + 2, 0) += 0.3;  // the head alone 0.3 m off: e_pos = 0.09 / 24
  EXPECT_NEAR(reward_of(sim, ref, &done), 0.5 * std::exp(-100 * 0.09 / 24) + 0.5, 1e-6);
  EXPECT_EQ(done, 1);
  sim = ref;
  for (int b = 0; b < 24; ++b) {  // every body turned 0.2 rad about world y: e_rot = 0.04
    const Quat q = quat_multiply(quat_from_axis_rotation(1, 0.2), {sim.at(sim.body_rotation, 4 * b, 0), sim.at(sim.body_rotation, 4 * b + 1, 0),
                                                                   sim.at(sim.body_rotation, 4 * b + 2, 0), sim.at(sim.body_rotation, 4 * b + 3, 0)});
    for (int k = 0; k < 4; ++k) sim.at(sim.body_rotation, 4 * b + k, 0) = q[static_cast<std::size_t>(k)];
    sim.at(sim.body_linear_velocity, 3 * b + 1, 0) += 1.0;  // e_vel = 1
    sim.at(sim.body_angular_velocity, 3 * b + 2, 0) -= 2.0; // e_angvel = 4
  }
  EXPECT_NEAR(reward_of(sim, ref), 0.5 + 0.3 * std::exp(-0.4) + 0.1 * std::exp(-0.1) + 0.1 * std::exp(-0.4), 1e-6);
}

// PHC's evaluation rule compares the mean body distance: one body 0.6 m off fails the strict
// rule at 0.5 m but not the mean; every body 0.6 m off fails both.
TEST(Tracking, MeanDistanceTerminationForEvaluation) {
  const MotionFrameBatch ref = sample(0, 1.0);
  TrackingRewardConfig phc;
  phc.termination_distance = 0.5;
  phc.termination_by_mean = true;
  TrackingRewardConfig strict = phc;
  strict.termination_by_mean = false;
  auto terminated = [&](const MotionFrameBatch& sim, const TrackingRewardConfig& c) {
    std::vector<float> reward(1);
    std::vector<std::uint8_t> done(1);
    tracking_reward(sim, ref, reward, done, c);
    return done[0];
  };
  MotionFrameBatch sim = ref;
  sim.at(sim.body_position, 3 * 13 + 2, 0) += 0.6;
  EXPECT_EQ(terminated(sim, strict), 1);
  EXPECT_EQ(terminated(sim, phc), 0);
  for (int b = 0; b < 24; ++b) sim.at(sim.body_position, 3 * b, 0) += 0.6;  // the head now ~0.85 m off
  EXPECT_EQ(terminated(sim, phc), 1);
  sim = ref;
  for (int b = 0; b < 24; ++b) sim.at(sim.body_position, 3 * b + 1, 0) += 0.49;  // mean 0.49 m: not yet
  EXPECT_EQ(terminated(sim, phc), 0);
}

TEST(Tracking, ProprioceptionOfATurnedRoot) {
  MotionFrameBatch s;
  s.resize(1);
  // Root at height 0.9 with heading +90 deg (its x axis along world y), standing (rest tilt +90 about x).
  const Quat root = quat_multiply(quat_from_axis_rotation(2, std::numbers::pi / 2), quat_from_axis_rotation(0, std::numbers::pi / 2));
  for (int b = 0; b < 24; ++b) {
    for (int k = 0; k < 4; ++k) s.at(s.body_rotation, 4 * b + k, 0) = root[static_cast<std::size_t>(k)];
    s.at(s.body_position, 3 * b + 2, 0) = 0.9;
  }
  s.at(s.body_position, 3 * 13 + 1, 0) = 0.5;  // the head 0.5 m along world y = 0.5 m ahead along the heading x
  s.at(s.body_linear_velocity, 3 * 0 + 1, 0) = 2.0;  // root moving along world y = forward
  std::vector<float> obs(kProprioceptionSize);
  proprioception(s, obs);
  EXPECT_FLOAT_EQ(obs[0], 0.9f);
  const float* head = &obs[1 + 3 * 12];  // bodies 1..23, the head is body 13
  EXPECT_NEAR(head[0], 0.5f, 1e-6);
  EXPECT_NEAR(head[1], 0.0f, 1e-6);
  // 6D of body 0 in the heading frame: only the rest tilt remains, x -> x, z -> -y.
  const float* rot = &obs[1 + 69];
  EXPECT_NEAR(rot[0], 1.0f, 1e-6);
  EXPECT_NEAR(rot[4], -1.0f, 1e-6);
  const float* vel = &obs[1 + 69 + 144];
  EXPECT_NEAR(vel[0], 2.0f, 1e-6);
  EXPECT_NEAR(vel[1], 0.0f, 1e-6);
}

// Turns a whole batch about world z by `angle` and shifts it horizontally.
MotionFrameBatch turned(MotionFrameBatch s, double angle) {
  const Quat r = quat_from_axis_rotation(2, angle);
  for (int b = 0; b < 24; ++b) {
    const auto rot3 = [&](MotionFrameBatch::Field& field, double dx, double dy) {
      const Vec3 v = quat_rotate(r, {s.at(field, 3 * b, 0), s.at(field, 3 * b + 1, 0), s.at(field, 3 * b + 2, 0)});
      s.at(field, 3 * b, 0) = v[0] + dx, s.at(field, 3 * b + 1, 0) = v[1] + dy, s.at(field, 3 * b + 2, 0) = v[2];
    };
    rot3(s.body_position, 3.0, -1.5);
    rot3(s.body_linear_velocity, 0, 0);
    rot3(s.body_angular_velocity, 0, 0);
    const Quat q = quat_multiply(r, {s.at(s.body_rotation, 4 * b, 0), s.at(s.body_rotation, 4 * b + 1, 0), s.at(s.body_rotation, 4 * b + 2, 0),
                                     s.at(s.body_rotation, 4 * b + 3, 0)});
    for (int k = 0; k < 4; ++k) s.at(s.body_rotation, 4 * b + k, 0) = q[static_cast<std::size_t>(k)];
  }
  return s;
}

TEST(Tracking, ObservationsAreHeadingInvariant) {
  const MotionFrameBatch sim = sample(3, 0.8), ref = sample(3, 0.9);  // walk with a turn
  std::vector<float> p0(kProprioceptionSize), p1(kProprioceptionSize), r0(kReferenceObservationSize), r1(kReferenceObservationSize);
  proprioception(sim, p0);
  reference_observation(sim, ref, r0);
  for (const double angle : {0.7, -2.5, 3.1}) {
    const MotionFrameBatch sim_t = turned(sim, angle), ref_t = turned(ref, angle);
    proprioception(sim_t, p1);
    reference_observation(sim_t, ref_t, r1);
    for (int i = 0; i < kProprioceptionSize; ++i) EXPECT_NEAR(p0[static_cast<std::size_t>(i)], p1[static_cast<std::size_t>(i)], 2e-5) << i;
    for (int i = 0; i < kReferenceObservationSize; ++i) EXPECT_NEAR(r0[static_cast<std::size_t>(i)], r1[static_cast<std::size_t>(i)], 2e-5) << i;
    EXPECT_NEAR(reward_of(sim_t, ref_t), reward_of(sim, ref), 1e-6);
  }
  // Not trivially invariant: the reference difference is not zero.
  double sum = 0;
  for (int i = 0; i < 72; ++i) sum += std::abs(r0[static_cast<std::size_t>(i)]);
  EXPECT_GT(sum, 0.01);
}

// Float states go through the engine's float SIMD kinematics (16 envs per lane block), double
// states one env at a time in double: the same state gives the same frames to float precision.
// With a mask only the masked envs are written, exactly as without one.
TEST(BodyState, FloatLanesAgreeWithDoubleAndMasksPickEnvs) {
  const engine::Model& model = humanoid_model();
  const HingeLayout layout = HingeLayout::build(model);
  const int n = 19;  // one full and one partial lane block
  engine::Simulator<float> float_sim(model, engine::StepConfig{});
  engine::Simulator<double> double_sim(model, engine::StepConfig{});
  auto float_state = float_sim.make_state(n);
  auto double_state = double_sim.make_state(n);
  std::vector<int> clips, envs;
  std::vector<double> times;
  for (int e = 0; e < n; ++e) {
    clips.push_back(e % bundled().clip_count());
    times.push_back(0.1 + 0.07 * e);
    envs.push_back(e);
  }
  MotionFrameBatch ref, from_float, from_double;
  bundled().sample(clips, times, ref);
  set_reference_state(model, layout, ref, envs, float_state);
  for (int e = 0; e < n; ++e) {  // the very same (float) numbers in both states
    for (int i = 0; i < model.nq; ++i) double_state.q(i, e) = float_state.q(i, e);
    for (int i = 0; i < model.nv; ++i) double_state.v(i, e) = float_state.v(i, e);
  }
  body_state_from_engine(model, layout, float_state, from_float);
  body_state_from_engine(model, layout, double_state, from_double);
  double worst_position = 0, worst_rotation = 0, worst_velocity = 0;
  for (int e = 0; e < n; ++e) {
    for (int c = 0; c < 72; ++c) {
      worst_position = std::max(worst_position, std::abs(from_float.at(from_float.body_position, c, e) - from_double.at(from_double.body_position, c, e)));
      for (const MotionFrameBatch::Field MotionFrameBatch::*field : {&MotionFrameBatch::body_linear_velocity, &MotionFrameBatch::body_angular_velocity}) {
        const double a = from_float.at(from_float.*field, c, e), b = from_double.at(from_double.*field, c, e);
        worst_velocity = std::max(worst_velocity, std::abs(a - b) / (1.0 + std::abs(b)));
      }
    }
    for (int c = 0; c < 96; ++c)
      worst_rotation = std::max(worst_rotation, std::abs(from_float.at(from_float.body_rotation, c, e) - from_double.at(from_double.body_rotation, c, e)));
    for (int h = 0; h < kHingeCount; ++h) {
      EXPECT_EQ(from_float.at(from_float.hinge_angle, h, e), from_double.at(from_double.hinge_angle, h, e));
      EXPECT_EQ(from_float.at(from_float.hinge_velocity, h, e), from_double.at(from_double.hinge_velocity, h, e));
    }
  }
  // float rounding over the 24-body chain: measured 4e-7 m, 2e-7 and 1e-6 relative
  EXPECT_LT(worst_position, 1e-5);
  EXPECT_LT(worst_rotation, 1e-5);
  EXPECT_LT(worst_velocity, 1e-5);
  std::printf("float vs double lanes: position %.2g m, rotation %.2g, velocity %.2g relative\n", worst_position, worst_rotation, worst_velocity);

  MotionFrameBatch masked;
  masked.resize(n);
  std::fill(masked.body_position.begin(), masked.body_position.end(), 7.0);
  std::vector<std::uint8_t> mask(n, 0);
  for (int e : {0, 3, 4, 17}) mask[static_cast<std::size_t>(e)] = 1;
  body_state_from_engine(model, layout, float_state, masked, mask.data());
  for (int e = 0; e < n; ++e) {
    for (int c = 0; c < 72; ++c) {
      EXPECT_EQ(masked.at(masked.body_position, c, e), mask[static_cast<std::size_t>(e)] ? from_float.at(from_float.body_position, c, e) : 7.0);
      if (mask[static_cast<std::size_t>(e)]) {
        EXPECT_EQ(masked.at(masked.body_angular_velocity, c, e), from_float.at(from_float.body_angular_velocity, c, e));
      }
    }
  }
}

TEST(BodyState, EngineStateFromTheReferenceReproducesIt) {
  const engine::Model& model = humanoid_model();
  const HingeLayout layout = HingeLayout::build(model);
  engine::Simulator<double> sim(model, engine::StepConfig{});
  auto state = sim.make_state(2);
  MotionFrameBatch ref;
  bundled().sample(std::vector<int>{0, 4}, std::vector<double>{1.2, 2.0}, ref);
  set_reference_state(model, layout, ref, std::vector<int>{0, 1}, state);
  MotionFrameBatch back;
  body_state_from_engine(model, layout, state, back);
  double worst_linear = 0, worst_angular = 0;
  for (int e = 0; e < 2; ++e) {
    for (int c = 0; c < 72; ++c) {
      EXPECT_NEAR(back.at(back.body_position, c, e), ref.at(ref.body_position, c, e), 1e-9) << c;
      if (c < 3) {  // the root's velocities are written directly: exact
        EXPECT_NEAR(back.at(back.body_angular_velocity, c, e), ref.at(ref.body_angular_velocity, c, e), 1e-9) << c;
        EXPECT_NEAR(back.at(back.body_linear_velocity, c, e), ref.at(ref.body_linear_velocity, c, e), 1e-9) << c;
      }
      worst_linear = std::max(worst_linear, std::abs(back.at(back.body_linear_velocity, c, e) - ref.at(ref.body_linear_velocity, c, e)));
      worst_angular = std::max(worst_angular, std::abs(back.at(back.body_angular_velocity, c, e) - ref.at(ref.body_angular_velocity, c, e)));
    }
  }
  // Other bodies' engine velocities follow from the hinge rates, the reference's from frame
  // differences of body frames; they agree to the finite-difference error at 30 Hz (measured
  // 0.28 m/s and 0.68 rad/s here); a sign or axis-frame mistake would be off by whole rad/s.
  EXPECT_LT(worst_linear, 0.3);
  EXPECT_LT(worst_angular, 1.0);
  std::printf("worst differences: linear %.4f m/s, angular %.4f rad/s\n", worst_linear, worst_angular);
}

}  // namespace
}  // namespace mpyr::humanoid
