// DownstreamTask: reference-state starts, proprioception + goal observations, goal schedules and
// the fall termination shared by the downstream tasks.
#include "rl/downstream_task.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "engine/contact_report.hpp"
#include "engine/random.hpp"
#include "humanoid/body_state.hpp"
#include "humanoid/smpl_skeleton.hpp"
#include "humanoid/tracking.hpp"

namespace mpyr::rl {
namespace {

constexpr uint64_t kGoalStream = 0x60a1'd4a3ull;  // goal draws apart from the episode starts
constexpr int kDrawsPerGoal = 64;                 // uniforms one goal draw may use
constexpr uint64_t kPlacementDraw = 1ull << 40;   // the draw index of an episode's object placement

}  // namespace

double GoalDraw::uniform(int index) const {
  if (index < 0 || index >= kDrawsPerGoal - 1)
    throw std::out_of_range("GoalDraw: uniform " + std::to_string(index) + " of at most " +
                            std::to_string(kDrawsPerGoal - 1));
  return engine::random_uniform(engine::mix64(seed ^ kGoalStream), env, episode,
                                draw * kDrawsPerGoal + static_cast<uint64_t>(index));
}

DownstreamTask::DownstreamTask(const engine::Model& model, const engine::StepConfig& physics,
                               std::shared_ptr<const humanoid::MotionLibrary> motions,
                               DownstreamTaskConfig config)
    : model_(model),
      plan_(engine::CollisionPlan::build(model, physics)),
      layout_(humanoid::HingeLayout::build(model)),
      motions_(std::move(motions)),
      config_(std::move(config)),
      counts_for_fall_(static_cast<size_t>(humanoid::kSmplJointCount), 1) {
  if (!motions_ || motions_->clip_count() == 0)
    throw std::invalid_argument(
        "DownstreamTask: episodes start from reference states and need a "
        "motion library with at least one clip");
  for (const std::string& foot : config_.feet) {
    const int joint = humanoid::smpl_joint_index(foot);
    if (joint < 0)
      throw std::invalid_argument("DownstreamTask: foot '" + foot + "' is not an SMPL body");
    counts_for_fall_[static_cast<size_t>(joint)] = 0;
  }
}

int DownstreamTask::obs_dim() const {
  return humanoid::kProprioceptionSize + goal_observation_dim();
}

std::span<const float> DownstreamTask::goal(int env) const {
  const size_t d = static_cast<size_t>(goal_dim());
  return std::span<const float>(goals_.data() + static_cast<size_t>(env) * d, d);
}

void DownstreamTask::set_goal(int env, std::span<const float> goal) {
  const size_t d = static_cast<size_t>(goal_dim());
  if (goal.size() != d)
    throw std::invalid_argument("DownstreamTask::set_goal: " + std::to_string(goal.size()) +
                                " numbers for a goal of " + std::to_string(d));
  std::copy(goal.begin(), goal.end(), goals_.begin() + static_cast<ptrdiff_t>(env * d));
}

void DownstreamTask::ensure_size(int num_envs) {
  const size_t n = static_cast<size_t>(num_envs);
  if (episode_.size() == n) return;
  goals_.assign(n * static_cast<size_t>(goal_dim()), 0.0f);
  episode_.assign(n, 0);
  draws_.assign(n, 0);
  next_draw_.assign(n, 0);
}

void DownstreamTask::redraw(std::span<const int> envs, const int32_t* episode_step) {
  if (envs.empty()) return;
  pending_.clear();
  const Schedule s = schedule();
  for (const int e : envs) {
    const size_t i = static_cast<size_t>(e);
    const GoalDraw draw{config_.seed, static_cast<uint64_t>(e) + config_.first_env,
                        static_cast<uint64_t>(episode_[i]),
                        static_cast<uint64_t>(draws_[i])};
    pending_.push_back(draw);
    // the last uniform of the draw sets how long the goal holds
    const int span = s.max_steps - s.min_steps + 1;
    const int hold =
        s.min_steps + std::min(span - 1, static_cast<int>(draw.uniform(kDrawsPerGoal - 2) * span));
    next_draw_[i] = (episode_step ? episode_step[e] : 0) + hold;
    draws_[i] += 1;
  }
  draw_goals(envs, pending_, humanoid_, goals_.data());
}

void DownstreamTask::begin_episodes(const uint8_t* start, const int64_t* episode_index,
                                    engine::BatchState<float>& state) {
  const int n = state.num_envs;
  ensure_size(n);
  envs_.clear();
  std::vector<uint64_t> episodes;
  for (int e = 0; e < n; ++e) {
    if (!start[e]) continue;
    envs_.push_back(e);
    episodes.push_back(static_cast<uint64_t>(episode_index[e]));
    episode_[static_cast<size_t>(e)] = episode_index[e];
    draws_[static_cast<size_t>(e)] = 0;
  }
  if (envs_.empty()) return;
  std::vector<int> clips(envs_.size());
  std::vector<double> times(envs_.size());
  std::vector<int> stream_envs(envs_);  // the envs' global indices key their starts
  for (int& e : stream_envs) e += static_cast<int>(config_.first_env);
  motions_->sample_starts(config_.seed, stream_envs, episodes, clips, times);
  if (initial_.num_envs != n) initial_.resize(n);
  std::vector<int> entries(envs_.size());
  std::iota(entries.begin(), entries.end(), 0);
  motions_->sample_into(entries, clips, times, initial_,
                        humanoid::MotionLibrary::Fields::root_and_hinges);
  humanoid::set_reference_state(model_, layout_, initial_, envs_, state);
  humanoid::body_state_from_engine(model_, layout_, state, humanoid_, start);
  humanoid_fresh_ = false;
  const std::vector<int> started = envs_;
  pending_.clear();
  for (const int e : started)  // the placement's draws: draw index kPlacementDraw of the episode
    pending_.push_back({config_.seed, static_cast<uint64_t>(e) + config_.first_env,
                        static_cast<uint64_t>(episode_[static_cast<size_t>(e)]), kPlacementDraw});
  place_objects(started, pending_, humanoid_, state);
  if (!started.empty()) humanoid::body_state_from_engine(model_, layout_, state, humanoid_, start);
  redraw(started, nullptr);
}

void DownstreamTask::observe(const engine::BatchState<float>& state, const int32_t*,
                             const uint8_t* mask, float* observations) {
  const int n = state.num_envs;
  ensure_size(n);
  if (mask || !humanoid_fresh_)
    humanoid::body_state_from_engine(model_, layout_, state, humanoid_, mask);
  humanoid_fresh_ = false;
  const size_t p = humanoid::kProprioceptionSize, dim = static_cast<size_t>(obs_dim());
  proprio_.resize(static_cast<size_t>(n) * p);
  humanoid::proprioception(humanoid_, proprio_);
  for (int e = 0; e < n; ++e) {
    if (mask && !mask[e]) continue;
    std::memcpy(observations + static_cast<size_t>(e) * dim,
                proprio_.data() + static_cast<size_t>(e) * p, sizeof(float) * p);
  }
  observe_goals(state, humanoid_, goals_.data(), mask, observations + p, static_cast<int>(dim));
}

void DownstreamTask::fall(const engine::BatchState<float>& state, const int32_t* episode_step,
                          uint8_t* terminated) {
  const int n = state.num_envs;
  engine::body_contact_forces(model_, plan_, state, body_forces_);
  for (int e = 0; e < n; ++e) {
    if (episode_step[e] <= 1) continue;  // ASE: not on the first step of an episode
    bool touches = false, low = false;
    for (int j = 0; j < humanoid::kSmplJointCount; ++j) {  // the humanoid's bodies only
      if (!counts_for_fall_[static_cast<size_t>(j)]) continue;
      const size_t body = static_cast<size_t>(layout_.body[static_cast<size_t>(j)]);
      touches = touches || body_forces_[body * n + e] > config_.fall_contact_force;
      low = low || humanoid_.at(humanoid_.body_position, 3 * j + 2, e) < config_.fall_height;
    }
    if (touches && low) terminated[e] = 1;
  }
}

void DownstreamTask::score(const engine::BatchState<float>& state, const int32_t* episode_step,
                           float* rewards, uint8_t* terminated, uint8_t* truncated) {
  const int n = state.num_envs;
  ensure_size(n);
  humanoid::body_state_from_engine(model_, layout_, state, humanoid_);
  humanoid_fresh_ = true;
  reward(state, humanoid_, goals_.data(), rewards);
  fall(state, episode_step, terminated);
  extra_terminations(state, terminated, truncated);
  envs_.clear();
  for (int e = 0; e < n; ++e)
    if (episode_step[e] >= next_draw_[static_cast<size_t>(e)]) envs_.push_back(e);
  const std::vector<int> due = envs_;
  redraw(due, episode_step);
}

void DownstreamTask::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  const int64_t n = static_cast<int64_t>(episode_.size());
  checkpoint.put(prefix + ".goals", {n, goal_dim()}, std::span<const float>(goals_));
  const auto doubles = [](const auto& values) {
    return std::vector<double>(values.begin(), values.end());
  };
  checkpoint.put(prefix + ".episode", {n}, std::span<const double>(doubles(episode_)));
  checkpoint.put(prefix + ".draws", {n}, std::span<const double>(doubles(draws_)));
  checkpoint.put(prefix + ".next_draw", {n}, std::span<const double>(doubles(next_draw_)));
}

void DownstreamTask::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  const int64_t n = checkpoint.at(prefix + ".episode").shape.at(0);
  ensure_size(static_cast<int>(n));
  checkpoint.get(prefix + ".goals", {n, goal_dim()}, std::span<float>(goals_));
  std::vector<double> values(static_cast<size_t>(n));
  checkpoint.get(prefix + ".episode", {n}, std::span<double>(values));
  episode_.assign(values.begin(), values.end());
  checkpoint.get(prefix + ".draws", {n}, std::span<double>(values));
  draws_.assign(values.begin(), values.end());
  checkpoint.get(prefix + ".next_draw", {n}, std::span<double>(values));
  next_draw_.assign(values.begin(), values.end());
  humanoid_fresh_ = false;
}

}  // namespace mpyr::rl
