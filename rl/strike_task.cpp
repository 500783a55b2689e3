// StrikeTask: target placement, observation, reward and the foul termination.
#include "rl/strike_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/contact_report.hpp"
#include "humanoid/smpl_skeleton.hpp"
#include "rl/heading.hpp"

namespace mpyr::rl {
namespace {

// Rotation matrix (row-major) of a unit quaternion (w, x, y, z).
std::array<double, 9> rotation(double w, double x, double y, double z) {
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

}  // namespace

StrikeTask::StrikeTask(const engine::Model& model, const engine::StepConfig& physics,
                       std::shared_ptr<const humanoid::MotionLibrary> motions,
                       DownstreamTaskConfig config, StrikeTaskConfig strike)
    : DownstreamTask(model, physics, std::move(motions), std::move(config)),
      strike_(std::move(strike)),
      target_body_(model.find_body(strike_.target_body)) {
  if (target_body_ < 0)
    throw std::invalid_argument("StrikeTask: the scene " + model.source_path + " has no body '" +
                                strike_.target_body + "' (compose the humanoid with " +
                                "assets/strike_target.xml)");
  const int joint = model.body_joint_start[static_cast<size_t>(target_body_)];
  if (model.body_joint_count[static_cast<size_t>(target_body_)] != 1 ||
      model.joint_type[static_cast<size_t>(joint)] != engine::JointType::Free)
    throw std::invalid_argument("StrikeTask: the target body '" + strike_.target_body +
                                "' needs one free joint");
  target_qpos_ = model.joint_qpos_adr[static_cast<size_t>(joint)];
  target_dof_ = model.joint_dof_adr[static_cast<size_t>(joint)];
  std::vector<int> strike_bodies;
  for (const std::string& name : strike_.strike_bodies) {
    const int b = model.find_body(name);
    if (b < 0)
      throw std::invalid_argument("StrikeTask: strike body '" + name + "' not in the scene");
    strike_bodies.push_back(b);
  }
  for (int j = 0; j < humanoid::kSmplJointCount; ++j) {
    const int b = model.find_body(humanoid::kSmplJointNames[static_cast<size_t>(j)]);
    if (std::find(strike_bodies.begin(), strike_bodies.end(), b) == strike_bodies.end())
      foul_bodies_.push_back(b);
  }
}

double StrikeTask::target_up_z(const engine::BatchState<float>& state, int env) const {
  const double x = state.q(target_qpos_ + 4, env), y = state.q(target_qpos_ + 5, env);
  return 1.0 - 2.0 * (x * x + y * y);  // R(2, 2)
}

void StrikeTask::place_objects(std::span<const int> envs, std::span<const GoalDraw> draws,
                               const humanoid::MotionFrameBatch& humanoid,
                               engine::BatchState<float>& state) {
  const double height = model().qpos0[static_cast<size_t>(target_qpos_ + 2)];
  for (size_t i = 0; i < envs.size(); ++i) {
    const int e = envs[i];
    const GoalDraw& d = draws[i];
    const bool near = d.uniform(0) < strike_.near_probability;
    const double distance = near ? d.uniform(1, strike_.near_min, strike_.near_max)
                                 : d.uniform(1, strike_.near_max, strike_.far_max);
    const double direction = d.uniform(2, 0.0, 2.0 * M_PI), yaw = d.uniform(3, 0.0, 2.0 * M_PI);
    const int q = target_qpos_;
    state.q(q + 0, e) = static_cast<float>(humanoid.at(humanoid.body_position, 0, e) +
                                           distance * std::cos(direction));
    state.q(q + 1, e) = static_cast<float>(humanoid.at(humanoid.body_position, 1, e) +
                                           distance * std::sin(direction));
    state.q(q + 2, e) = static_cast<float>(height);
    state.q(q + 3, e) = static_cast<float>(std::cos(yaw / 2));
    state.q(q + 4, e) = 0.0f;
    state.q(q + 5, e) = 0.0f;
    state.q(q + 6, e) = static_cast<float>(std::sin(yaw / 2));
    for (int k = 0; k < 6; ++k) state.v(target_dof_ + k, e) = 0.0f;
  }
}

void StrikeTask::observe_goals(const engine::BatchState<float>& state,
                               const humanoid::MotionFrameBatch& humanoid, const float*,
                               const uint8_t* mask, float* out, int stride) {
  const int q = target_qpos_, v = target_dof_;
  for (int e = 0; e < state.num_envs; ++e) {
    if (mask && !mask[e]) continue;
    const RootHeading heading(humanoid, e);
    float* row = out + static_cast<size_t>(e) * stride;
    int k = 0;
    const auto put_local = [&](double x, double y, double z) {
      double lx, ly;
      heading.to_local(x, y, lx, ly);
      row[k++] = static_cast<float>(lx);
      row[k++] = static_cast<float>(ly);
      row[k++] = static_cast<float>(z);
    };
    put_local(state.q(q, e) - humanoid.at(humanoid.body_position, 0, e),
              state.q(q + 1, e) - humanoid.at(humanoid.body_position, 1, e), state.q(q + 2, e));
    const auto r =
        rotation(state.q(q + 3, e), state.q(q + 4, e), state.q(q + 5, e), state.q(q + 6, e));
    put_local(r[0], r[3], r[6]);  // x axis
    put_local(r[2], r[5], r[8]);  // z axis
    put_local(state.v(v, e), state.v(v + 1, e), state.v(v + 2, e));
    // the free joint's angular velocity is in the body frame: R w in the world
    const double wx = state.v(v + 3, e), wy = state.v(v + 4, e), wz = state.v(v + 5, e);
    put_local(r[0] * wx + r[1] * wy + r[2] * wz, r[3] * wx + r[4] * wy + r[5] * wz,
              r[6] * wx + r[7] * wy + r[8] * wz);
  }
}

void StrikeTask::reward(const engine::BatchState<float>& state,
                        const humanoid::MotionFrameBatch& humanoid, const float*, float* rewards) {
  const int q = target_qpos_;
  for (int e = 0; e < state.num_envs; ++e) {
    const double up_z = target_up_z(state, e);
    if (up_z < strike_.down_up_z) {
      rewards[e] = 1.0f;
      continue;
    }
    const double dx = state.q(q, e) - humanoid.at(humanoid.body_position, 0, e);
    const double dy = state.q(q + 1, e) - humanoid.at(humanoid.body_position, 1, e);
    const double distance = std::hypot(dx, dy);
    const double v_dir = distance > 0.0 ? (humanoid.at(humanoid.body_linear_velocity, 0, e) * dx +
                                           humanoid.at(humanoid.body_linear_velocity, 1, e) * dy) /
                                              distance
                                        : 0.0;
    const double error = std::max(strike_.target_speed - v_dir, 0.0);
    const double velocity = v_dir > 0.0 ? std::exp(-strike_.velocity_scale * error * error) : 0.0;
    rewards[e] = static_cast<float>(strike_.rotation_weight * std::max(1.0 - up_z, 0.0) +
                                    strike_.velocity_weight * velocity);
  }
}

void StrikeTask::extra_terminations(const engine::BatchState<float>& state, uint8_t* terminated,
                                    uint8_t*) {
  force_.resize(static_cast<size_t>(state.num_envs));
  for (const int b : foul_bodies_) {
    engine::pair_contact_forces(model(), collision_plan(), state, target_body_, b, force_);
    for (int e = 0; e < state.num_envs; ++e)
      if (force_[static_cast<size_t>(e)] > strike_.foul_force) terminated[e] = 1;
  }
}

}  // namespace mpyr::rl
