// HumanoidEnv: the batched SMPL-humanoid environment every humanoid task runs in. One control step
// (30 Hz) = PD targets from the decisions (the action-interface plug-in, rl/action_interface.hpp;
// the raw PD mapping by default), then `substeps` physics steps of 1/120 s for all envs in
// lockstep; a task plug-in supplies observations, rewards, terminations and episode starts
// (e.g. reference-state initialisation), all batched. Episodes end on task termination, on a
// flagged (diverged) lane, or by truncation at max_episode_steps; ended envs restart at once.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/step.hpp"
#include "engine/trajectory.hpp"
#include "nn/checkpoint.hpp"
#include "nn/communicator.hpp"
#include "rl/action_interface.hpp"
#include "rl/pd_action.hpp"
#include "rl/vec_env.hpp"

namespace mpyr::rl {

class HumanoidTask {
 public:
  virtual ~HumanoidTask() = default;
  virtual int obs_dim() const = 0;
  // Puts every env with start[e] != 0 at the beginning of episode episode_index[e]: its state
  // (qpos, qvel, PD targets) in `state`, and whatever the task tracks per env.
  virtual void begin_episodes(const uint8_t* start, const int64_t* episode_index,
                              engine::BatchState<float>& state) = 0;
  // Observations of the envs with mask[e] != 0 (every env when mask is null), rows of obs_dim().
  virtual void observe(const engine::BatchState<float>& state, const int32_t* episode_step,
                       const uint8_t* mask, float* observations) = 0;
  // Reward and termination of the control step just taken, every env; a task may also end an
  // episode without failure (truncated, e.g. its reference clip ran out). Both arrive zeroed.
  virtual void score(const engine::BatchState<float>& state, const int32_t* episode_step,
                     float* rewards, uint8_t* terminated, uint8_t* truncated) = 0;
  // Whether the task writes guide_targets(): PD targets [num_envs, nu] that imitate its reference
  // for the next control step (as of the last observe()), for an auxiliary imitation loss.
  virtual bool provides_guide() const { return false; }
  virtual void guide_targets(float* /*targets*/) const {}
  // What the task shows in a recorded trajectory beside the bodies (target markers, channels),
  // for its first recorder.trajectory().env_count envs, once per captured frame; none by default.
  virtual void record(engine::TrajectoryRecorder& /*recorder*/) const {}
  // Per-env task state for checkpoints (e.g. which clip an env tracks); none by default.
  virtual void save(nn::Checkpoint&, const std::string& /*prefix*/) const {}
  virtual void load(const nn::Checkpoint&, const std::string& /*prefix*/) {}
};

struct HumanoidEnvConfig {
  int num_envs = 256;
  int substeps = 4;             // physics steps per control step
  int max_episode_steps = 300;  // control steps, then truncation
  double action_scale = 1.0;    // multiplies the PHC action scales
  engine::StepConfig physics;
  double control_dt() const { return substeps * physics.timestep; }  // s per control step
};

class HumanoidEnv final : public VecEnv {
 public:
  // interface: null for the raw PD interface (RawPdInterface with config.action_scale).
  HumanoidEnv(const engine::Model& model, HumanoidEnvConfig config,
              std::shared_ptr<HumanoidTask> task,
              std::shared_ptr<ActionInterface> interface = nullptr);
  int num_envs() const override { return config_.num_envs; }
  int obs_dim() const override { return task_->obs_dim(); }
  int action_dim() const override { return interface_->action_dim(); }
  VecEnvStep reset(uint64_t seed) override;
  VecEnvStep step(const float* actions) override;

  // The observations etc. of the last reset() or step(), e.g. to resume PPO after load().
  VecEnvStep current() const { return view(); }
  // Everything a resumed run needs to continue bit-exactly from a rollout boundary: the batch
  // state (warm starts included), episode counters and returns, the last step's outputs, the
  // task's state. load() throws nn::CheckpointError naming the tensor on a mismatch.
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix);

  // When set, the recorder captures the state after every control step (for --record).
  void set_recorder(engine::TrajectoryRecorder* recorder) { recorder_ = recorder; }

  const engine::Simulator<float>& simulator() const { return simulator_; }
  const engine::BatchState<float>& state() const { return state_; }
  const HumanoidEnvConfig& config() const { return config_; }
  // Episode statistics since the last clear: completed episodes, mean length and return, and how
  // many ended by termination, truncation or a flagged lane.
  struct EpisodeStats {
    int64_t episodes = 0, terminated = 0, truncated = 0, flagged = 0;
    double length_sum = 0.0, return_sum = 0.0;
  };
  const EpisodeStats& episode_stats() const { return stats_; }
  void clear_episode_stats() { stats_ = {}; }
  // Wall time spent in physics and in the task since construction (s).
  double physics_seconds() const { return physics_seconds_; }
  double task_seconds() const { return task_seconds_; }

 private:
  VecEnvStep view() const;
  void update_guide_actions();

  HumanoidEnvConfig config_;
  std::shared_ptr<HumanoidTask> task_;
  engine::Simulator<float> simulator_;
  engine::BatchState<float> state_;
  PdActionMap actions_;  // the raw mapping, for the task's guide actions
  std::shared_ptr<ActionInterface> interface_;
  uint64_t seed_ = 0;
  std::vector<float> observations_, final_observations_, rewards_;
  std::vector<float> guide_targets_, guide_actions_;  // empty when the task gives no guide
  std::vector<uint8_t> terminated_, truncated_, decision_mask_, ended_;
  std::vector<uint8_t> decision_columns_;  // [num_envs, action_dim] when the interface gives them
  bool has_columns_ = false;
  void update_decision_columns();
  std::vector<int32_t> episode_step_;
  std::vector<int64_t> episode_index_;
  std::vector<int> reset_envs_;  // envs whose episode ended in this step
  std::vector<double> episode_return_;
  EpisodeStats stats_;
  double physics_seconds_ = 0.0, task_seconds_ = 0.0;
  engine::TrajectoryRecorder* recorder_ = nullptr;
};

// The episode statistics of every rank's env of a data-parallel run, summed in rank order (a
// collective); `local` itself with one rank.
HumanoidEnv::EpisodeStats episodes_over_ranks(const HumanoidEnv::EpisodeStats& local,
                                              nn::Communicator& communicator);

}  // namespace mpyr::rl
