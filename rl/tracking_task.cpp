// TrackingTask: reference-state initialisation, observations, reward and termination, batched.
#include "rl/tracking_task.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "humanoid/body_state.hpp"

namespace mpyr::rl {

TrackingTask::TrackingTask(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
                           TrackingTaskConfig config)
    : model_(model), layout_(humanoid::HingeLayout::build(model)), motions_(std::move(motions)),
      config_(std::move(config)) {
  if (!motions_ || motions_->clip_count() == 0) throw std::invalid_argument("TrackingTask: empty motion library");
  for (int c : config_.fixed_clips) {
    if (c < 0 || c >= motions_->clip_count()) throw std::invalid_argument("TrackingTask: fixed clip out of range");
  }
}

double TrackingTask::time_of(int env, int episode_step) const {
  return start_time_[static_cast<size_t>(env)] + episode_step * config_.control_dt;
}

void TrackingTask::update_reference(const int32_t* episode_step, int step_offset, const uint8_t* mask) {
  const size_t n = clip_.size();
  if (static_cast<size_t>(reference_.num_envs) != n || reference_time_.size() != n) {
    reference_.resize(static_cast<int>(n));
    reference_time_.assign(n, std::numeric_limits<double>::quiet_NaN());
  }
  std::vector<int> envs, clips;
  std::vector<double> times;
  for (size_t e = 0; e < n; ++e) {
    if (mask && !mask[e]) continue;
    const int env = static_cast<int>(e);
    const double time = time_of(env, episode_step[e] + step_offset);
    if (time == reference_time_[e]) continue;  // NaN never matches
    envs.push_back(env);
    clips.push_back(clip_[e]);
    times.push_back(time);
    reference_time_[e] = time;
  }
  motions_->sample_into(envs, clips, times, reference_);
}

void TrackingTask::invalidate_reference(int env) {
  if (static_cast<size_t>(env) < reference_time_.size())
    reference_time_[static_cast<size_t>(env)] = std::numeric_limits<double>::quiet_NaN();
}

void TrackingTask::begin_episodes(const uint8_t* start, const int64_t* episode_index, engine::BatchState<float>& state) {
  const int n = state.num_envs;
  if (static_cast<int>(clip_.size()) != n) {
    clip_.assign(n, 0);
    start_time_.assign(n, 0.0);
  }
  std::vector<int> envs;
  std::vector<uint64_t> episodes;
  for (int e = 0; e < n; ++e) {
    if (!start[e]) continue;
    envs.push_back(e);
    episodes.push_back(static_cast<uint64_t>(episode_index[e]));
  }
  if (envs.empty()) return;
  std::vector<int> clips(envs.size());
  std::vector<double> times(envs.size());
  if (config_.fixed_clips.empty() && start_weights_) {
    motions_->sample_starts(config_.seed, envs, episodes, *start_weights_, clips, times);
  } else if (config_.fixed_clips.empty()) {
    motions_->sample_starts(config_.seed, envs, episodes, clips, times);
  } else {
    for (size_t i = 0; i < envs.size(); ++i) {
      clips[i] = config_.fixed_clips[static_cast<size_t>(envs[i]) % config_.fixed_clips.size()];
      times[i] = 0.0;
    }
  }
  for (size_t i = 0; i < envs.size(); ++i) {
    clip_[static_cast<size_t>(envs[i])] = clips[i];
    start_time_[static_cast<size_t>(envs[i])] = times[i];
    invalidate_reference(envs[i]);
  }
  // Into entries 0, 1, ... of a batch that keeps its size, so that it is not reallocated at every
  // restart, and only what set_reference_state reads.
  if (initial_.num_envs != n) initial_.resize(n);
  std::vector<int> entries(envs.size());
  std::iota(entries.begin(), entries.end(), 0);
  motions_->sample_into(entries, clips, times, initial_, humanoid::MotionLibrary::Fields::root_and_hinges);
  humanoid::set_reference_state(model_, layout_, initial_, envs, state);
  humanoid_fresh_ = false;
}

void TrackingTask::observe(const engine::BatchState<float>& state, const int32_t* episode_step, const uint8_t* mask,
                           float* observations) {
  // score() of this step already read the same state; after restarts only the masked envs changed.
  if (mask || !humanoid_fresh_) humanoid::body_state_from_engine(model_, layout_, state, humanoid_, mask);
  humanoid_fresh_ = false;
  update_reference(episode_step, 1, mask);  // the reference at the next control step
  humanoid::tracking_observation(humanoid_, reference_, mask, observations);
  const size_t n = static_cast<size_t>(state.num_envs);
  if (observed_step_.size() != n) observed_step_.assign(n, 0);
  for (size_t e = 0; e < n; ++e)
    if (!mask || mask[e]) observed_step_[e] = episode_step[e];
}

void TrackingTask::score(const engine::BatchState<float>& state, const int32_t* episode_step, float* rewards,
                         uint8_t* terminated, uint8_t* truncated) {
  const int n = state.num_envs;
  humanoid::body_state_from_engine(model_, layout_, state, humanoid_);
  humanoid_fresh_ = true;
  update_reference(episode_step, 0, nullptr);
  humanoid::tracking_reward(humanoid_, reference_, std::span<float>(rewards, n), std::span<uint8_t>(terminated, n),
                            config_.reward);
  if (config_.keep_scored_frames) {
    scored_humanoid_ = humanoid_;
    scored_reference_ = reference_;
  }
  if (config_.free_run) {
    std::fill(terminated, terminated + n, 0);
    return;
  }
  for (int e = 0; e < n; ++e) {
    // the clip ends: the next reference would lie past its last frame
    truncated[e] = time_of(e, episode_step[e] + 1) > motions_->duration(clip_[static_cast<size_t>(e)]);
  }
}

void TrackingTask::future_reference_observations(const engine::BatchState<float>& state, std::span<const int> offsets,
                                                 const uint8_t* mask, float* out) {
  const int n = static_cast<int>(clip_.size());
  const size_t width = humanoid::kReferenceObservationSize, row = width * offsets.size();
  if (future_.num_envs != n) future_.resize(n);
  if (observed_step_.size() != static_cast<size_t>(n)) observed_step_.assign(static_cast<size_t>(n), 0);
  humanoid::body_state_from_engine(model_, layout_, state, future_humanoid_, mask);
  future_rows_.resize(static_cast<size_t>(n) * width);
  std::vector<int> envs, clips;
  for (int e = 0; e < n; ++e) {
    if (mask && !mask[e]) continue;
    envs.push_back(e);
    clips.push_back(clip_[static_cast<size_t>(e)]);
  }
  std::vector<double> times(envs.size());
  for (size_t k = 0; k < offsets.size(); ++k) {
    for (size_t i = 0; i < envs.size(); ++i)
      times[i] = time_of(envs[i], observed_step_[static_cast<size_t>(envs[i])] + offsets[k]);
    motions_->sample_into(envs, clips, times, future_);
    humanoid::reference_observation(future_humanoid_, future_, future_rows_);
    for (const int e : envs)
      std::copy_n(future_rows_.data() + static_cast<size_t>(e) * width, width,
                  out + static_cast<size_t>(e) * row + k * width);
  }
}

void TrackingTask::guide_targets(float* targets) const {
  const int n = reference_.num_envs;
  const int nu = model_.nu();
  for (size_t h = 0; h < humanoid::kHingeCount; ++h) {
    const int u = layout_.actuator[h];
    if (u < 0) continue;
    const double qpos0 = model_.qpos0[static_cast<size_t>(layout_.qpos[h])];
    for (int e = 0; e < n; ++e)
      targets[static_cast<size_t>(e) * nu + u] = static_cast<float>(reference_.at(reference_.hinge_angle, static_cast<int>(h), e) + qpos0);
  }
}

void TrackingTask::set_clip_weights(std::vector<double> weights) {
  std::optional<humanoid::MotionLibrary::StartWeights> start;
  if (!weights.empty()) start = motions_->start_weights(weights);  // throws before anything changes
  start_weights_ = std::move(start);
  clip_weights_ = std::move(weights);
}

void TrackingTask::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  const std::vector<double> clips(clip_.begin(), clip_.end());
  checkpoint.put(prefix + ".clip", {static_cast<int64_t>(clips.size())}, std::span<const double>(clips));
  checkpoint.put(prefix + ".start_time", {static_cast<int64_t>(start_time_.size())}, std::span<const double>(start_time_));
  if (!observed_step_.empty()) {
    const std::vector<double> steps(observed_step_.begin(), observed_step_.end());
    checkpoint.put(prefix + ".observed_step", {static_cast<int64_t>(steps.size())}, std::span<const double>(steps));
  }
  if (!clip_weights_.empty())
    checkpoint.put(prefix + ".clip_weights", {static_cast<int64_t>(clip_weights_.size())},
                   std::span<const double>(clip_weights_));
}

void TrackingTask::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  const int64_t n = checkpoint.at(prefix + ".clip").shape.at(0);
  std::vector<double> clips(static_cast<size_t>(n));
  checkpoint.get(prefix + ".clip", {n}, std::span<double>(clips));
  clip_.assign(clips.begin(), clips.end());
  start_time_.resize(static_cast<size_t>(n));
  checkpoint.get(prefix + ".start_time", {n}, std::span<double>(start_time_));
  reference_time_.assign(static_cast<size_t>(n), std::numeric_limits<double>::quiet_NaN());  // of other episodes
  if (checkpoint.contains(prefix + ".observed_step")) {
    std::vector<double> steps(static_cast<size_t>(n));
    checkpoint.get(prefix + ".observed_step", {n}, std::span<double>(steps));
    observed_step_.assign(steps.begin(), steps.end());
  }
  std::vector<double> weights;
  if (checkpoint.contains(prefix + ".clip_weights")) {
    weights.resize(static_cast<size_t>(motions_->clip_count()));
    checkpoint.get(prefix + ".clip_weights", {static_cast<int64_t>(weights.size())}, std::span<double>(weights));
  }
  set_clip_weights(std::move(weights));
}

}  // namespace mpyr::rl
