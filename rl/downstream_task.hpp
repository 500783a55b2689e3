// DownstreamTask: what the downstream tasks of the paper (speed, reach, strike; PULSE and ASE
// define them) share on HumanoidEnv. Episodes start from reference states of the motion library
// (a random clip at a random time); the observation is the proprioception s^p (358, the first
// columns, which the pyramid's decoders condition on) followed by the task's goal observation;
// each env holds a goal of goal_dim() numbers that is drawn at the episode start and redrawn on a
// schedule (every [min, max] control steps, uniform); an episode is terminated by a fall as in
// ASE/PULSE: after the first step, some body other than the feet touches something (> 0.1 N)
// while some body other than the feet is below 0.15 m. Goals, schedules and draw counters are
// kept in save/load, and every draw is a pure function of (seed, env, episode, draw), so a run
// does not depend on batch size or thread count. A concrete task supplies, batched over envs,
// how goals are drawn, observed and rewarded.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "engine/collision.hpp"
#include "engine/step_config.hpp"
#include "humanoid/hinge_layout.hpp"
#include "humanoid/motion_library.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::rl {

struct DownstreamTaskConfig {
  uint64_t seed = 1;
  // The run-wide index of env 0 in a data-parallel run (rl/tracking_task.hpp): every draw is keyed
  // by the global env index.
  uint64_t first_env = 0;
  double control_dt = 1.0 / 30.0;   // s per control step
  double fall_height = 0.15;        // m: a non-foot body below this, while one touches, is a fall
  double fall_contact_force = 0.1;  // N
  // Bodies whose contacts and height never count as a fall (ASE's contact bodies; SMPL names).
  std::vector<std::string> feet = {"L_Ankle", "L_Toe", "R_Ankle", "R_Toe"};
};

// Counter-based uniform draws for one goal draw of one env: uniform(i) in [0, 1).
struct GoalDraw {
  uint64_t seed, env, episode, draw;
  double uniform(int index) const;
  double uniform(int index, double low, double high) const {
    return low + (high - low) * uniform(index);
  }
};

class DownstreamTask : public HumanoidTask {
 public:
  // physics: the env's step config (the task reads contacts through the same collision plan).
  DownstreamTask(const engine::Model& model, const engine::StepConfig& physics,
                 std::shared_ptr<const humanoid::MotionLibrary> motions,
                 DownstreamTaskConfig config);
  int obs_dim() const final;
  void begin_episodes(const uint8_t* start, const int64_t* episode_index,
                      engine::BatchState<float>& state) final;
  void observe(const engine::BatchState<float>& state, const int32_t* episode_step,
               const uint8_t* mask, float* observations) final;
  void score(const engine::BatchState<float>& state, const int32_t* episode_step, float* rewards,
             uint8_t* terminated, uint8_t* truncated) final;
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const final;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix) final;

  // The task's name and width of its goal observation.
  virtual std::string name() const = 0;
  virtual int goal_observation_dim() const = 0;
  virtual int goal_dim() const = 0;
  // Env e's goal (goal_dim() numbers) and the humanoid as the last score() or observe() saw it.
  std::span<const float> goal(int env) const;
  void set_goal(int env, std::span<const float> goal);
  const humanoid::MotionFrameBatch& humanoid() const { return humanoid_; }
  // The control step of env e's episode at which its goal is redrawn next.
  int32_t next_draw_step(int env) const { return next_draw_[static_cast<size_t>(env)]; }

 protected:
  struct Schedule {
    int min_steps, max_steps;  // a goal holds for a uniform whole number of steps in [min, max]
  };
  virtual Schedule schedule() const = 0;
  // A new goal for each env envs[i] into goals [num_envs, goal_dim()] (row envs[i]), from
  // draws[i] and the humanoid's current body state.
  virtual void draw_goals(std::span<const int> envs, std::span<const GoalDraw> draws,
                          const humanoid::MotionFrameBatch& humanoid, float* goals) = 0;
  // Objects of the scene (strike: the target) placed for each env envs[i] at its episode start,
  // after the humanoid took its reference state; nothing by default.
  virtual void place_objects(std::span<const int> /*envs*/, std::span<const GoalDraw> /*draws*/,
                             const humanoid::MotionFrameBatch& /*humanoid*/,
                             engine::BatchState<float>& /*state*/) {}
  // Goal observations of the envs with mask[e] != 0 (every env when null) into out + e * stride.
  virtual void observe_goals(const engine::BatchState<float>& state,
                             const humanoid::MotionFrameBatch& humanoid, const float* goals,
                             const uint8_t* mask, float* out, int stride) = 0;
  // The reward of the control step just taken for every env (the goals it pursued).
  virtual void reward(const engine::BatchState<float>& state,
                      const humanoid::MotionFrameBatch& humanoid, const float* goals,
                      float* rewards) = 0;
  // A task may also end episodes itself (strike: the target knocked over); none by default.
  virtual void extra_terminations(const engine::BatchState<float>&, uint8_t*, uint8_t*) {}
  const engine::Model& model() const { return model_; }
  const engine::CollisionPlan& collision_plan() const { return plan_; }
  const DownstreamTaskConfig& config() const { return config_; }

 private:
  void ensure_size(int num_envs);
  void redraw(std::span<const int> envs, const int32_t* episode_step);
  void fall(const engine::BatchState<float>& state, const int32_t* episode_step,
            uint8_t* terminated);

  engine::Model model_;
  engine::CollisionPlan plan_;
  humanoid::HingeLayout layout_;
  std::shared_ptr<const humanoid::MotionLibrary> motions_;
  DownstreamTaskConfig config_;
  std::vector<uint8_t> counts_for_fall_;  // per SMPL body: 0 for the feet
  humanoid::MotionFrameBatch humanoid_, initial_;
  bool humanoid_fresh_ = false;  // humanoid_ is the state score() just read
  std::vector<float> goals_;
  std::vector<int64_t> episode_;    // per env: its episode index (draw keys)
  std::vector<int64_t> draws_;      // per env: goal draws in this episode so far
  std::vector<int32_t> next_draw_;  // per env: episode step of the next draw
  std::vector<float> proprio_;
  std::vector<double> body_forces_;
  std::vector<int> envs_;
  std::vector<GoalDraw> pending_;
};

}  // namespace mpyr::rl
