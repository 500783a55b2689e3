// Closed-loop distillation of a temporal pyramid level L in {2, 3} (paper, "Closed Loop
// Distillation" and "Recursive Temporal Interfaces"), every lower level frozen. The student acts
// through its own path: at each of its block boundaries b it samples z_L ~ q_L(z | s^p_b, goal_b)
// (goal: reference observations of the frames goal_offsets steps ahead), and the fused runtime
// unfolds z_L -> D_L -> ... -> D_1 -> PD targets in the engine. The targets are the frozen lower
// level's tracking latent controller on the states the student visits: z-bar_(L-1) at each child
// boundary b + j H_(L-1) is the level-(L-1) encoder mean there. Per block:
//   L = (1/C) sum_children ||D_L(z_L, s^p_c, j_c) - z-bar_c||_2 + beta_L(t) (1/B) sum_blocks KL(q_L
//   || p_L)
//       + w_ar (1/P) sum_(consecutive blocks of an episode) ||mu_b - phi mu_(b-1)||_2
// Blocks begin at every rollout start and at every episode start, so a block never spans two
// rollouts (rollouts are a multiple of H_L long) and is cut short only by an episode's end.
// A learner of the shared run loop (pyramid/distillation_learner.hpp); its checkpoint holds the
// whole pyramid, Adam moments and env.
#pragma once

#include <memory>
#include <vector>

#include "nn/adam.hpp"
#include "nn/tensor.hpp"
#include "pyramid/distill_config.hpp"
#include "pyramid/distillation_learner.hpp"
#include "pyramid/pyramid_model.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "pyramid/vae_trainer.hpp"
#include "rl/gaussian_policy.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/run_loop.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid {

class LevelDistillation final : public DistillationLearner {
 public:
  // lower: the frozen levels 1 .. L-1 (L = config.level); task: the env's tracking task (the
  // future reference frames of the goals).
  // teacher: the tracking teacher, needed only for the action term (config.action_weight > 0).
  // communicator: the ranks of a data-parallel run (pyramid/distillation_learner.hpp).
  LevelDistillation(rl::HumanoidEnv& env, rl::TrackingTask& task, PyramidModel lower,
                    DistillConfig config, rl::GaussianPolicy* teacher = nullptr,
                    nn::Communicator& communicator = nn::single_process());

  void collect_rollout() override;
  DistillUpdateStats update() override;

  struct RolloutStats {  // the sums over every rank's envs
    double reward_sum = 0.0;
    double target_error_sum = 0.0;  // sum over children of ||z-hat - z-bar||_2
    int64_t children = 0, blocks = 0;
    double targets_s = 0.0, student_s = 0.0;
  };
  const RolloutStats& rollout_stats() const { return rollout_; }

 private:
  LatentLevel& level() { return model_.level(level_); }
  void log_rollout(rl::LogLine& log) const override;
  double rollout_reward_sum() const override { return rollout_.reward_sum; }
  // The raw encoder inputs of level `level` (frozen or trained), [s^p, goal], of the envs with
  // mask[e] != 0 into rows (one per env, in env order, their ids in envs): s^p from the
  // observation, the goal from it (the next frame) or from the task's future reference frames.
  void encoder_inputs(int level, const float* observations, const uint8_t* mask,
                      nn::Tensor<float>& rows, std::vector<int>& envs);

  rl::TrackingTask& task_;
  rl::GaussianPolicy* teacher_;
  int level_;
  std::unique_ptr<PyramidRuntime> runtime_;
  int obs_dim_;
  RolloutStats rollout_;

  // Rollout storage. Blocks (encoder rows) and children (decoder rows) in the order they began.
  struct Block {
    int env = 0;
    bool continues = false;  // the previous block of this env in the rollout is of the same episode
  };
  std::vector<Block> blocks_;
  std::vector<int> child_block_, child_phase_;
  std::vector<float> block_inputs_, block_noise_;  // [blocks, width] flat
  std::vector<float> child_proprio_, child_targets_;               // [children, width] flat
  // The action term's rows: at level 2 its children; at level 3 every control step, under the
  // child (level-2 block) it belongs to, at its phase in that block. Level-1 s^p, level-2 s^p
  // (level 3), the teacher's action a^T.
  std::vector<float> child_proprio1_, child_actions_, action_proprio2_;
  std::vector<int> action_child_, action_phase_;
  std::vector<int> open_block_;  // [num_envs]: the block an env's children belong to, -1 none
  std::vector<int> open_child_;  // [num_envs]: the child an env's steps belong to (level 3's action rows)

  // Step buffers.
  nn::Tensor<float> teacher_obs_, proprio_, inputs_, goals_, mean_, log_std_, noise_, target_rows_,
      actions_;
  std::vector<int> envs_, action_envs_;
  std::vector<uint8_t> mask_;
  // Minibatch buffers, grown on demand.
  nn::Tensor<float> mb_inputs_, mb_noise_, mb_proprio_, mb_targets_, mb_proprio1_, mb_proprio2_, mb_actions_;
  std::vector<uint8_t> mb_continues_;
  std::vector<int> mb_child_block_, mb_action_parent_, mb_action_phase_;
  std::vector<std::vector<int>> env_blocks_;  // per env: its blocks in time order
};

}  // namespace mpyr::pyramid
