// Inverted-pendulum balance on the engine: the MJCF model, the per-env option (held action),
// reward, termination, truncation and auto-reset with counter-based initial states.
#include "rl/pendulum_balance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/mjcf_loader.hpp"
#include "engine/random.hpp"

namespace mpyr::rl {
namespace {

// A 0.5 m rod (about 1.5 kg) on a hinge about y at the world origin, pointing up at θ = 0.
const char* kPendulumXml = R"(
<mujoco model="pendulum balance">
  <worldbody>
    <body name="pole" pos="0 0 0">
      <joint name="hinge" type="hinge" axis="0 1 0" damping="0.01"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.5" size="0.03" density="1000"/>
    </body>
  </worldbody>
</mujoco>)";

engine::StepConfig step_config() {
  engine::StepConfig config;
  config.contacts = false;
  config.joint_limits = false;
  return config;
}

}  // namespace

PendulumBalance::PendulumBalance(PendulumBalanceConfig config)
    : config_(std::move(config)),
      simulator_(engine::load_mjcf_string(kPendulumXml, "pendulum_balance.xml"), step_config()),
      state_(simulator_.make_state(config_.num_envs)) {
  if (config_.num_envs <= 0 || config_.substeps <= 0 || config_.max_episode_steps <= 0 || config_.durations.empty())
    throw std::invalid_argument("PendulumBalance: num_envs, substeps, max_episode_steps > 0 and durations non-empty");
  for (const int duration : config_.durations)
    if (duration <= 0) throw std::invalid_argument("PendulumBalance: durations must be > 0");
  const size_t n = static_cast<size_t>(config_.num_envs);
  observations_.assign(n * 3, 0.0f);
  final_observations_.assign(n * 3, 0.0f);
  rewards_.assign(n, 0.0f);
  held_action_.assign(n, 0.0f);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  decision_mask_.assign(n, 1);
  episode_step_.assign(n, 0);
  decision_step_.assign(n, 0);
  episode_index_.assign(n, 0);
  episode_return_.assign(n, 0.0);
}

void PendulumBalance::observe(int env, float* row) const {
  const float angle = state_.q(0, env);
  row[0] = std::sin(angle);
  row[1] = std::cos(angle);
  row[2] = state_.v(0, env);
}

void PendulumBalance::start_episode(int env) {
  const size_t e = static_cast<size_t>(env);
  state_.reset_env(simulator_.model(), env);
  const uint64_t episode = static_cast<uint64_t>(episode_index_[e]);
  const double u0 = engine::random_uniform(seed_, static_cast<uint64_t>(env), episode, 0);
  const double u1 = engine::random_uniform(seed_, static_cast<uint64_t>(env), episode, 1);
  state_.q(0, env) = static_cast<float>((2.0 * u0 - 1.0) * config_.initial_angle);
  state_.v(0, env) = static_cast<float>((2.0 * u1 - 1.0) * config_.initial_speed);
  episode_step_[e] = 0;
  decision_step_[e] = 0;
  episode_return_[e] = 0.0;
  decision_mask_[e] = 1;
}

VecEnvStep PendulumBalance::view() const {
  return {observations_, rewards_, terminated_, truncated_, final_observations_, decision_mask_};
}

VecEnvStep PendulumBalance::reset(uint64_t seed) {
  seed_ = seed;
  state_.reset_all(simulator_.model());
  clear_episode_stats();
  for (int env = 0; env < config_.num_envs; ++env) {
    const size_t e = static_cast<size_t>(env);
    episode_index_[e] = 0;
    start_episode(env);
    observe(env, observations_.data() + e * 3);
    rewards_[e] = 0.0f;
    terminated_[e] = truncated_[e] = 0;
  }
  return view();
}

VecEnvStep PendulumBalance::step(const float* actions) {
  for (int env = 0; env < config_.num_envs; ++env) {
    const size_t e = static_cast<size_t>(env);
    if (decision_mask_[e]) {
      held_action_[e] = std::clamp(actions[e], -1.0f, 1.0f);
      decision_step_[e] = 0;
    }
    state_.applied_force[e] = static_cast<float>(held_action_[e] * config_.max_torque);  // dof 0
  }
  for (int s = 0; s < config_.substeps; ++s) simulator_.step(state_);
  for (int env = 0; env < config_.num_envs; ++env) {
    const size_t e = static_cast<size_t>(env);
    const double angle = state_.q(0, env);
    const double ratio = angle / config_.termination_angle;
    const double reward = 1.0 - ratio * ratio - 0.01 * held_action_[e] * held_action_[e];
    rewards_[e] = static_cast<float>(reward);
    episode_return_[e] += reward;
    ++episode_step_[e];
    ++decision_step_[e];
    terminated_[e] = std::fabs(angle) > config_.termination_angle || state_.flagged[e];
    truncated_[e] = !terminated_[e] && episode_step_[e] >= config_.max_episode_steps;
    const int duration = config_.durations[e % config_.durations.size()];
    decision_mask_[e] = decision_step_[e] >= duration;
    if (terminated_[e] || truncated_[e]) {
      observe(env, final_observations_.data() + e * 3);
      ++episodes_;
      return_sum_ += episode_return_[e];
      ++episode_index_[e];
      start_episode(env);
    }
    observe(env, observations_.data() + e * 3);
  }
  return view();
}

}  // namespace mpyr::rl
