// TrackingTask: the motion-tracking teacher's task (PHC-style, the paper's teacher) on HumanoidEnv.
// Episodes start on a reference clip at a random time with the reference state (reference-state
// initialisation); observations are proprioception s^p (358) followed by the reference
// observation for the next control step (576); reward and the 0.25 m termination follow PHC
// (humanoid/tracking.hpp). An episode is truncated when its clip runs out.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"
#include "humanoid/tracking.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/reference_switch.hpp"

namespace mpyr::rl {

// Episode starts off the reference (PHC trains recovery from perturbed and fallen states): a share
// of episodes, drawn per (env, episode) from the seed, start from the reference state with every
// hinge angle moved by N(0, hinge_sigma) (kept inside its range), every hinge velocity by
// N(0, hinge_velocity_sigma) and the root pushed horizontally by a velocity of uniform direction
// and magnitude uniform in [0, push_speed]. share 0 (the default) leaves every start on the reference.
struct StartPerturbation {
  double share = 0.0;
  double hinge_sigma = 0.1;           // rad
  double hinge_velocity_sigma = 1.0;  // rad/s
  double push_speed = 0.5;            // m/s
  bool operator==(const StartPerturbation&) const = default;
};

struct TrackingTaskConfig {
  uint64_t seed = 1;
  // The run-wide index of env 0 (a rank of a data-parallel run steps envs first_env, ...): every
  // random stream is keyed by that global index, so N ranks of E envs draw what one process of
  // N E envs draws.
  uint64_t first_env = 0;
  double control_dt = 1.0 / 30.0;  // s per control step (4 physics steps of 1/120 s)
  humanoid::TrackingRewardConfig reward;
  // Evaluation: env e tracks clip fixed_clips[e] from time 0 instead of a sampled start.
  std::vector<int> fixed_clips;
  // Probes without a reference to follow (mpyr probe sample): no termination and no truncation at
  // a clip's end (the reference holds its last frame), so episodes end only at the env's cap.
  bool free_run = false;
  // Clips never drawn for episode starts (a held-out split), whatever the library's weights or
  // set_clip_weights say; evaluation still plays them through fixed_clips.
  std::vector<int> held_out_clips;
  StartPerturbation perturbation;
  // Transitions: a share of episodes switches clip mid-episode (rl/reference_switch.hpp).
  ReferenceSwitchConfig switches;
  // Keep copies of the frames score() compared (last_humanoid / last_reference), for metrics.
  bool keep_scored_frames = false;
};

class TrackingTask final : public HumanoidTask {
 public:
  TrackingTask(const engine::Model& model, std::shared_ptr<const humanoid::MotionLibrary> motions,
               TrackingTaskConfig config);
  int obs_dim() const override { return humanoid::kTrackingObservationSize; }
  void begin_episodes(const uint8_t* start, const int64_t* episode_index, engine::BatchState<float>& state) override;
  void observe(const engine::BatchState<float>& state, const int32_t* episode_step, const uint8_t* mask,
               float* observations) override;
  void score(const engine::BatchState<float>& state, const int32_t* episode_step, float* rewards,
             uint8_t* terminated, uint8_t* truncated) override;
  // The guide is the reference pose of the next control step: PD targets = reference hinge angles.
  bool provides_guide() const override { return true; }
  void guide_targets(float* targets) const override;
  // The checkpoint keeps the held-out clips, the start perturbation and the switches with the task
  // state; load() adopts them, so a resumed run starts its episodes as the uninterrupted one.
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const override;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix) override;
  const TrackingTaskConfig& config() const { return config_; }

  // The reference and the simulated humanoid that the last score() compared (kept only with
  // config.keep_scored_frames), for evaluation metrics.
  const humanoid::MotionFrameBatch& last_reference() const { return scored_reference_; }
  const humanoid::MotionFrameBatch& last_humanoid() const { return scored_humanoid_; }
  // The clip env `env` tracks now (its current segment's).
  int clip_of(int env) const { return clip_[static_cast<size_t>(env)]; }
  // The reference segment of env `env` at control step `episode_step`: the current one, or the
  // scheduled next one from its first step on.
  ReferenceSegment segment_at(int env, int episode_step) const;

  // Episode starts draw clips by these weights (one per clip; MotionLibrary::start_weights checks
  // them, and a refused vector changes nothing) instead of the library's, from the next begin_episodes on; an empty vector restores the
  // library's. Kept in save/load, so a resumed run draws as the uninterrupted one. PHC raises the
  // weight of clips its policy fails (apps: train teacher --focus-failures).
  void set_clip_weights(std::vector<double> weights);
  const std::vector<double>& clip_weights() const { return clip_weights_; }
  double time_of(int env, int episode_step) const;

  // Goals of the pyramid's higher encoders: for every env with mask[e] != 0 (all when null), the
  // reference observations (576 each, humanoid::reference_observation) of the reference frames
  // offsets[k] control steps after the one the last observe() saw, against the humanoid in
  // `state` (the state that observe() saw); row e of out [num_envs, 576 * offsets.size()] holds
  // them in order. The episode steps it counts from are kept in save/load.
  void future_reference_observations(const engine::BatchState<float>& state, std::span<const int> offsets,
                                     const uint8_t* mask, float* out);

 private:
  // Makes reference_ hold, for every env with mask[e] != 0 (every env when null), the reference
  // at control step episode_step[e] + step_offset; only envs whose entry is of another time are
  // sampled.
  void update_reference(const int32_t* episode_step, int step_offset, const uint8_t* mask);
  void invalidate_reference(int env);
  void resize_envs(size_t n);
  void prepare_switches();  // the clips switches may go to and the pose matcher
  bool in_pending(int env, int episode_step) const;
  // start_weights_ from clip_weights_ (the library's when empty) with the held-out clips at 0.
  void rebuild_start_weights();
  void perturb_starts(std::span<const int> envs, std::span<const uint64_t> episodes,
                      engine::BatchState<float>& state) const;
  // Switches: draws whether a starting episode switches, schedules an env's next segment, and
  // makes the scheduled segment current once its step is reached.
  void start_segments(int env, uint64_t episode);
  void schedule_switch(int env);
  void promote_segments(const int32_t* episode_step);
  // Samples (clip, time) of the segments of `envs` at their steps into `out` and anchors them.
  void sample_segments(const std::vector<int>& envs, const std::vector<int>& steps, humanoid::MotionFrameBatch& out) const;

  engine::Model model_;
  humanoid::HingeLayout layout_;
  std::shared_ptr<const humanoid::MotionLibrary> motions_;
  TrackingTaskConfig config_;
  // Current segment of each env (clip, start time, start step, anchor), the scheduled next one
  // (start_step < 0: none), whether the episode switches, how many switches it drew, its episode
  // index (for the draws) and a serial that tells segments apart in the reference cache.
  std::vector<int> clip_;
  std::vector<double> start_time_;
  std::vector<int> segment_step_;
  std::vector<humanoid::HorizontalAnchor> anchor_;
  std::vector<ReferenceSegment> pending_;
  std::vector<uint8_t> switching_;
  std::vector<int> switch_draws_;
  std::vector<uint64_t> episode_;
  std::vector<uint32_t> serial_, reference_serial_;
  std::vector<int> switch_clips_;                // clips a switch may go to (not held out)
  std::unique_ptr<ClipMatcher> matcher_;         // only with switches
  std::vector<double> clip_weights_;  // empty: the library's
  std::optional<humanoid::MotionLibrary::StartWeights> start_weights_;  // none: the library's own
  humanoid::MotionFrameBatch humanoid_, reference_, scored_humanoid_, scored_reference_, initial_, future_,
      future_humanoid_;
  std::vector<int32_t> observed_step_;  // episode step of each env at its last observe()
  std::vector<float> future_rows_;      // [num_envs, 576] of one offset
  // Time of each env's entry of reference_, NaN where it has none or its episode restarted since.
  // score() asks for the time that the last observe() sampled (the next control step), so it
  // finds its reference here; sampling is a pure function of (clip, time), so reusing an entry
  // gives exactly what sampling again would.
  std::vector<double> reference_time_;
  bool humanoid_fresh_ = false;  // humanoid_ reflects the current state (set by score)
};

}  // namespace mpyr::rl
