// TrackingTask: reference-state initialisation, observations, reward and termination, batched.
#include "rl/tracking_task.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "engine/random.hpp"
#include "humanoid/body_state.hpp"

namespace mpyr::rl {
namespace {
constexpr uint64_t kSwitchPurpose = 0x5357495443484553ull;  // "SWITCHES"
}  // namespace

TrackingTask::TrackingTask(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
                           TrackingTaskConfig config)
    : model_(model), layout_(humanoid::HingeLayout::build(model)), motions_(std::move(motions)),
      config_(std::move(config)) {
  if (!motions_ || motions_->clip_count() == 0) throw std::invalid_argument("TrackingTask: empty motion library");
  for (int c : config_.fixed_clips) {
    if (c < 0 || c >= motions_->clip_count()) throw std::invalid_argument("TrackingTask: fixed clip out of range");
  }
  for (int c : config_.held_out_clips) {
    if (c < 0 || c >= motions_->clip_count()) throw std::invalid_argument("TrackingTask: held-out clip out of range");
  }
  const StartPerturbation& p = config_.perturbation;
  if (!(p.share >= 0.0 && p.share <= 1.0) || !(p.hinge_sigma >= 0.0) || !(p.hinge_velocity_sigma >= 0.0) ||
      !(p.push_speed >= 0.0))
    throw std::invalid_argument("TrackingTask: start perturbation needs a share in [0, 1] and sigmas and push speed >= 0");
  const ReferenceSwitchConfig& w = config_.switches;
  if (!(w.share >= 0.0 && w.share <= 1.0) || w.earliest_step < 1 || w.latest_step < w.earliest_step ||
      !(w.max_match_rms > 0.0))
    throw std::invalid_argument(
        "TrackingTask: switches need a share in [0, 1], 1 <= earliest_step <= latest_step and max_match_rms > 0");
  rebuild_start_weights();
  prepare_switches();
}

void TrackingTask::prepare_switches() {
  switch_clips_.clear();
  matcher_.reset();
  if (config_.switches.share <= 0.0) return;
  for (int c = 0; c < motions_->clip_count(); ++c)
    if (std::find(config_.held_out_clips.begin(), config_.held_out_clips.end(), c) == config_.held_out_clips.end())
      switch_clips_.push_back(c);
  if (switch_clips_.size() < 2) throw std::invalid_argument("TrackingTask: switches need two clips to switch between");
  matcher_ = std::make_unique<ClipMatcher>(*motions_);
}

void TrackingTask::rebuild_start_weights() {
  if (clip_weights_.empty() && config_.held_out_clips.empty()) {
    start_weights_.reset();
    return;
  }
  std::vector<double> weights = clip_weights_;
  if (weights.empty())
    for (int c = 0; c < motions_->clip_count(); ++c) weights.push_back(motions_->clip(c).weight);
  if (static_cast<int>(weights.size()) == motions_->clip_count())
    for (int c : config_.held_out_clips) weights[static_cast<size_t>(c)] = 0.0;
  start_weights_ = motions_->start_weights(weights);  // throws for a wrong count or all-zero weights
}

bool TrackingTask::in_pending(int env, int episode_step) const {
  const size_t e = static_cast<size_t>(env);
  return e < pending_.size() && pending_[e].start_step >= 0 && episode_step >= pending_[e].start_step;
}

ReferenceSegment TrackingTask::segment_at(int env, int episode_step) const {
  if (in_pending(env, episode_step)) return pending_[static_cast<size_t>(env)];
  const size_t e = static_cast<size_t>(env);
  return {clip_[e], start_time_[e], segment_step_[e], anchor_[e]};
}

double TrackingTask::time_of(int env, int episode_step) const {
  const ReferenceSegment segment = segment_at(env, episode_step);
  return segment.start_time + (episode_step - segment.start_step) * config_.control_dt;
}

void TrackingTask::resize_envs(size_t n) {
  if (clip_.size() == n && segment_step_.size() == n) return;
  clip_.resize(n, 0);
  start_time_.resize(n, 0.0);
  segment_step_.assign(n, 0);
  anchor_.assign(n, humanoid::HorizontalAnchor{});
  ReferenceSegment none;
  none.start_step = -1;
  pending_.assign(n, none);
  switching_.assign(n, 0);
  switch_draws_.assign(n, 0);
  episode_.assign(n, 0);
  serial_.assign(n, 0);
}

void TrackingTask::start_segments(int env, uint64_t episode) {
  const size_t e = static_cast<size_t>(env);
  segment_step_[e] = 0;
  anchor_[e] = humanoid::HorizontalAnchor{};
  pending_[e].start_step = -1;
  ++serial_[e];
  episode_[e] = episode;
  switch_draws_[e] = 0;
  switching_[e] = matcher_ && config_.fixed_clips.empty() &&
                  engine::random_uniform(config_.seed ^ kSwitchPurpose, e + config_.first_env, episode, 0) <
                      config_.switches.share;
  schedule_switch(env);
}

void TrackingTask::schedule_switch(int env) {
  const size_t e = static_cast<size_t>(env);
  if (!switching_[e]) return;
  const ReferenceSwitchConfig& w = config_.switches;
  const uint64_t seed = config_.seed ^ kSwitchPurpose;
  const uint64_t draw = 1 + 2 * static_cast<uint64_t>(switch_draws_[e]++);
  const int span = w.latest_step - w.earliest_step + 1;
  const int step = segment_step_[e] + w.earliest_step +
                   std::min(span - 1, static_cast<int>(engine::random_uniform(seed, e + config_.first_env, episode_[e], draw) * span));
  // the current segment's reference at the switch, anchored
  humanoid::MotionFrameBatch at_switch;
  at_switch.resize(1);
  const int clips[1] = {clip_[e]};
  const double time = start_time_[e] + (step - segment_step_[e]) * config_.control_dt;
  const double times[1] = {time};
  motions_->sample(clips, times, at_switch);
  if (!anchor_[e].identity()) humanoid::apply_anchor(anchor_[e], at_switch, 0);
  std::vector<int> candidates;
  for (const int c : switch_clips_)
    if (c != clip_[e]) candidates.push_back(c);
  const std::vector<FeasibleSwitch> feasible = feasible_switches(*matcher_, candidates, at_switch, 0,
                                                      kSwitchTailSteps * config_.control_dt, w.max_match_rms);
  if (feasible.empty()) {  // no clip the humanoid could go on with: the same one continues, the next try a window later
    pending_[e] = {clip_[e], time, step, anchor_[e]};
    return;
  }
  const int count = static_cast<int>(feasible.size());
  const FeasibleSwitch& target = feasible[static_cast<size_t>(
      std::min(count - 1, static_cast<int>(engine::random_uniform(seed, e + config_.first_env, episode_[e], draw + 1) * count)))];
  pending_[e] = plan_switch(*motions_, target, step, at_switch, 0);
}

void TrackingTask::promote_segments(const int32_t* episode_step) {
  for (size_t e = 0; e < pending_.size(); ++e) {
    if (!in_pending(static_cast<int>(e), episode_step[e])) continue;
    const ReferenceSegment next = pending_[e];
    clip_[e] = next.clip;
    start_time_[e] = next.start_time;
    segment_step_[e] = next.start_step;
    anchor_[e] = next.anchor;
    pending_[e].start_step = -1;
    ++serial_[e];  // the cached reference of the pending segment had this serial
    schedule_switch(static_cast<int>(e));
  }
}

void TrackingTask::sample_segments(const std::vector<int>& envs, const std::vector<int>& steps,
                                   humanoid::MotionFrameBatch& out) const {
  std::vector<int> clips(envs.size());
  std::vector<double> times(envs.size());
  std::vector<humanoid::HorizontalAnchor> anchors(envs.size());
  bool anchored = false;
  for (size_t i = 0; i < envs.size(); ++i) {
    const ReferenceSegment segment = segment_at(envs[i], steps[i]);
    clips[i] = segment.clip;
    times[i] = segment.start_time + (steps[i] - segment.start_step) * config_.control_dt;
    anchors[i] = segment.anchor;
    anchored = anchored || !segment.anchor.identity();
  }
  motions_->sample_into(envs, clips, times, out);
  if (anchored)
    for (size_t i = 0; i < envs.size(); ++i)
      if (!anchors[i].identity()) humanoid::apply_anchor(anchors[i], out, envs[i]);
}

void TrackingTask::update_reference(const int32_t* episode_step, int step_offset, const uint8_t* mask) {
  const size_t n = clip_.size();
  if (static_cast<size_t>(reference_.num_envs) != n || reference_time_.size() != n) {
    reference_.resize(static_cast<int>(n));
    reference_time_.assign(n, std::numeric_limits<double>::quiet_NaN());
    reference_serial_.assign(n, 0);
  }
  std::vector<int> envs, steps;
  for (size_t e = 0; e < n; ++e) {
    if (mask && !mask[e]) continue;
    const int env = static_cast<int>(e), step = episode_step[e] + step_offset;
    const double time = time_of(env, step);
    const uint32_t serial = serial_[e] + (in_pending(env, step) ? 1u : 0u);
    if (time == reference_time_[e] && serial == reference_serial_[e]) continue;  // NaN never matches
    envs.push_back(env);
    steps.push_back(step);
    reference_time_[e] = time;
    reference_serial_[e] = serial;
  }
  sample_segments(envs, steps, reference_);
}

void TrackingTask::invalidate_reference(int env) {
  if (static_cast<size_t>(env) < reference_time_.size())
    reference_time_[static_cast<size_t>(env)] = std::numeric_limits<double>::quiet_NaN();
}

void TrackingTask::begin_episodes(const uint8_t* start, const int64_t* episode_index, engine::BatchState<float>& state) {
  const int n = state.num_envs;
  resize_envs(static_cast<size_t>(n));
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
  std::vector<int> stream_envs(envs);  // the envs' global indices key their starts
  for (int& e : stream_envs) e += static_cast<int>(config_.first_env);
  if (config_.fixed_clips.empty() && start_weights_) {
    motions_->sample_starts(config_.seed, stream_envs, episodes, *start_weights_, clips, times);
  } else if (config_.fixed_clips.empty()) {
    motions_->sample_starts(config_.seed, stream_envs, episodes, clips, times);
  } else {
    for (size_t i = 0; i < envs.size(); ++i) {
      clips[i] = config_.fixed_clips[static_cast<size_t>(envs[i]) % config_.fixed_clips.size()];
      times[i] = 0.0;
    }
  }
  for (size_t i = 0; i < envs.size(); ++i) {
    clip_[static_cast<size_t>(envs[i])] = clips[i];
    start_time_[static_cast<size_t>(envs[i])] = times[i];
    start_segments(envs[i], episodes[i]);
    invalidate_reference(envs[i]);
  }
  // Into entries 0, 1, ... of a batch that keeps its size, so that it is not reallocated at every
  // restart, and only what set_reference_state reads.
  if (initial_.num_envs != n) initial_.resize(n);
  std::vector<int> entries(envs.size());
  std::iota(entries.begin(), entries.end(), 0);
  motions_->sample_into(entries, clips, times, initial_, humanoid::MotionLibrary::Fields::root_and_hinges);
  humanoid::set_reference_state(model_, layout_, initial_, envs, state);
  if (config_.perturbation.share > 0.0 && config_.fixed_clips.empty()) perturb_starts(envs, episodes, state);
  humanoid_fresh_ = false;
}

void TrackingTask::perturb_starts(std::span<const int> envs, std::span<const uint64_t> episodes,
                                  engine::BatchState<float>& state) const {
  // Draw indices of the counter-based stream of (seed ^ purpose, env, episode); index 0 picks the
  // episode, 1-2 the push, then 2 normals per hinge (angle, velocity).
  constexpr uint64_t kPurpose = 0x5045525455524231ull;  // "PERTURB1"
  const StartPerturbation& p = config_.perturbation;
  const uint64_t seed = config_.seed ^ kPurpose;
  for (size_t i = 0; i < envs.size(); ++i) {
    const int e = envs[i];
    const uint64_t env = static_cast<uint64_t>(e) + config_.first_env, episode = episodes[i];
    if (engine::random_uniform(seed, env, episode, 0) >= p.share) continue;
    const double heading = 6.283185307179586 * engine::random_uniform(seed, env, episode, 1);
    const double speed = p.push_speed * engine::random_uniform(seed, env, episode, 2);
    state.v(layout_.root_dof + 0, e) += static_cast<float>(speed * std::cos(heading));
    state.v(layout_.root_dof + 1, e) += static_cast<float>(speed * std::sin(heading));
    for (size_t h = 0; h < humanoid::kHingeCount; ++h) {
      const uint64_t draw = 2 + h;  // random_normal uses uniforms 2 * draw and 2 * draw + 1
      // the noise does not carry a hinge past its range (MuJoCo's range is of qpos); a reference
      // already outside it stays where it is
      const double reference = state.q(layout_.qpos[h], e);
      const double angle = reference + p.hinge_sigma * engine::random_normal(seed, env, episode, 2 * draw);
      const double lower = std::min(layout_.range_lower[h], reference), upper = std::max(layout_.range_upper[h], reference);
      state.q(layout_.qpos[h], e) = static_cast<float>(std::clamp(angle, lower, upper));
      state.v(layout_.dof[h], e) +=
          static_cast<float>(p.hinge_velocity_sigma * engine::random_normal(seed, env, episode, 2 * draw + 1));
    }
  }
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
  promote_segments(episode_step);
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
    truncated[e] = time_of(e, episode_step[e] + 1) > motions_->duration(segment_at(e, episode_step[e] + 1).clip);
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
  std::vector<int> envs;
  for (int e = 0; e < n; ++e) {
    if (mask && !mask[e]) continue;
    envs.push_back(e);
  }
  std::vector<int> steps(envs.size());
  for (size_t k = 0; k < offsets.size(); ++k) {
    for (size_t i = 0; i < envs.size(); ++i) steps[i] = observed_step_[static_cast<size_t>(envs[i])] + offsets[k];
    sample_segments(envs, steps, future_);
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
  std::vector<double> previous = std::move(clip_weights_);
  clip_weights_ = std::move(weights);
  try {
    rebuild_start_weights();
  } catch (...) {  // a refused vector changes nothing
    clip_weights_ = std::move(previous);
    throw;
  }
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
  if (!config_.held_out_clips.empty()) {
    const std::vector<double> held_out(config_.held_out_clips.begin(), config_.held_out_clips.end());
    checkpoint.put(prefix + ".held_out_clips", {static_cast<int64_t>(held_out.size())}, std::span<const double>(held_out));
  }
  if (config_.perturbation.share > 0.0) {
    const StartPerturbation& p = config_.perturbation;
    const double values[4] = {p.share, p.hinge_sigma, p.hinge_velocity_sigma, p.push_speed};
    checkpoint.put(prefix + ".start_perturbation", {4}, std::span<const double>(values));
  }
  if (config_.switches.share > 0.0) {
    const ReferenceSwitchConfig& w = config_.switches;
    const double values[4] = {w.share, static_cast<double>(w.earliest_step), static_cast<double>(w.latest_step),
                              w.max_match_rms};
    checkpoint.put(prefix + ".switches", {4}, std::span<const double>(values));
    // per env: segment step, anchor (3), pending (step, clip, time, anchor 3), switching, draws, episode
    constexpr int64_t kWidth = 13;
    const size_t n = clip_.size();
    std::vector<double> rows(n * kWidth);
    for (size_t e = 0; e < n; ++e) {
      const ReferenceSegment& p = pending_[e];
      // anchors of switches have from = 0 (rl/reference_switch.hpp): (yaw, to_x, to_y)
      const double row[kWidth] = {static_cast<double>(segment_step_[e]), anchor_[e].yaw, anchor_[e].to_x, anchor_[e].to_y,
                                  static_cast<double>(p.start_step), static_cast<double>(p.clip), p.start_time,
                                  p.anchor.yaw, p.anchor.to_x, p.anchor.to_y, static_cast<double>(switching_[e]),
                                  static_cast<double>(switch_draws_[e]), static_cast<double>(episode_[e])};
      std::copy_n(row, kWidth, rows.data() + e * kWidth);
    }
    checkpoint.put(prefix + ".segments", {static_cast<int64_t>(n), kWidth}, std::span<const double>(rows));
  }
}

void TrackingTask::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  const int64_t n = checkpoint.at(prefix + ".clip").shape.at(0);
  std::vector<double> clips(static_cast<size_t>(n));
  checkpoint.get(prefix + ".clip", {n}, std::span<double>(clips));
  clip_.clear();
  resize_envs(static_cast<size_t>(n));
  clip_.assign(clips.begin(), clips.end());
  start_time_.resize(static_cast<size_t>(n));
  checkpoint.get(prefix + ".start_time", {n}, std::span<double>(start_time_));
  reference_time_.assign(static_cast<size_t>(n), std::numeric_limits<double>::quiet_NaN());  // of other episodes
  if (checkpoint.contains(prefix + ".observed_step")) {
    std::vector<double> steps(static_cast<size_t>(n));
    checkpoint.get(prefix + ".observed_step", {n}, std::span<double>(steps));
    observed_step_.assign(steps.begin(), steps.end());
  }
  config_.held_out_clips.clear();
  if (checkpoint.contains(prefix + ".held_out_clips")) {
    const int64_t count = checkpoint.at(prefix + ".held_out_clips").shape.at(0);
    std::vector<double> held_out(static_cast<size_t>(count));
    checkpoint.get(prefix + ".held_out_clips", {count}, std::span<double>(held_out));
    for (const double c : held_out) {
      if (!(c >= 0 && c < motions_->clip_count()))
        throw std::invalid_argument("TrackingTask: the checkpoint's held-out clip " + std::to_string(c) +
                                    " is not a clip of this motion set");
      config_.held_out_clips.push_back(static_cast<int>(c));
    }
  }
  config_.perturbation = StartPerturbation{};
  if (checkpoint.contains(prefix + ".start_perturbation")) {
    double values[4];
    checkpoint.get(prefix + ".start_perturbation", {4}, std::span<double>(values));
    config_.perturbation = {values[0], values[1], values[2], values[3]};
  }
  config_.switches = ReferenceSwitchConfig{};
  if (checkpoint.contains(prefix + ".switches")) {
    double values[4];
    checkpoint.get(prefix + ".switches", {4}, std::span<double>(values));
    config_.switches = {values[0], static_cast<int>(values[1]), static_cast<int>(values[2]), values[3]};
    constexpr int64_t kWidth = 13;
    std::vector<double> rows(static_cast<size_t>(n * kWidth));
    checkpoint.get(prefix + ".segments", {n, kWidth}, std::span<double>(rows));
    for (size_t e = 0; e < static_cast<size_t>(n); ++e) {
      const double* row = rows.data() + e * kWidth;
      segment_step_[e] = static_cast<int>(row[0]);
      anchor_[e] = {row[1], 0.0, 0.0, row[2], row[3]};
      pending_[e] = {static_cast<int>(row[5]), row[6], static_cast<int>(row[4]), {row[7], 0.0, 0.0, row[8], row[9]}};
      switching_[e] = static_cast<uint8_t>(row[10]);
      switch_draws_[e] = static_cast<int>(row[11]);
      episode_[e] = static_cast<uint64_t>(row[12]);
    }
  }
  std::vector<double> weights;
  if (checkpoint.contains(prefix + ".clip_weights")) {
    weights.resize(static_cast<size_t>(motions_->clip_count()));
    checkpoint.get(prefix + ".clip_weights", {static_cast<int64_t>(weights.size())}, std::span<double>(weights));
  }
  set_clip_weights(std::move(weights));
  prepare_switches();
}

}  // namespace mpyr::rl
