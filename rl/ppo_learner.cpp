// PpoLearner: one PPO iteration with its timing split and log values.
#include "rl/ppo_learner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "engine/trajectory.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::rl {

IterationResult PpoLearner::iterate(LogLine& log, bool last) {
  env_.clear_episode_stats();
  std::unique_ptr<engine::TrajectoryRecorder> recorder;
  nn::Communicator& communicator = ppo_.communicator();
  if (last && !record_path_.empty() && communicator.is_root()) {  // rank 0 holds envs 0, 1, ...
    recorder = std::make_unique<engine::TrajectoryRecorder>(
        env_.simulator().model(), std::min(record_envs_, env_.num_envs()),
        env_.config().control_dt());
    env_.set_recorder(recorder.get());
  }
  const double physics_before = env_.physics_seconds(), task_before = env_.task_seconds();
  auto t0 = std::chrono::steady_clock::now();
  ppo_.collect_rollout(env_);
  const double rollout_seconds = seconds_since(t0);
  if (recorder) {
    env_.set_recorder(nullptr);
    recorder->write(record_path_);
    std::fprintf(stderr, "trajectory %s (last rollout, %d envs)\n", record_path_.c_str(),
                 recorder->trajectory().env_count);
  }
  t0 = std::chrono::steady_clock::now();
  const PpoUpdateStats stats = ppo_.update();
  const double update_seconds = seconds_since(t0);
  const double physics = env_.physics_seconds() - physics_before,
               task = env_.task_seconds() - task_before;
  const HumanoidEnv::EpisodeStats episodes = episodes_over_ranks(env_.episode_stats(), communicator);
  const double per_episode = episodes.episodes ? 1.0 / static_cast<double>(episodes.episodes) : 0.0;
  log.add("simulation_s", physics, "%.4f")
      .add("task_s", task, "%.4f")
      .add("inference_s", rollout_seconds - physics - task, "%.4f")
      .add("update_s", update_seconds, "%.4f")
      .add("mean_reward", stats.mean_reward, "%.6f")
      .add_count("episodes", episodes.episodes)
      .add("mean_episode_length", episodes.length_sum * per_episode, "%.3f")
      .add("mean_episode_return", episodes.return_sum * per_episode, "%.4f")
      .add_count("terminated", episodes.terminated)
      .add_count("truncated", episodes.truncated)
      .add_count("flagged", episodes.flagged)
      // episodes that ended without failing (clip end or episode cap) over all that ended
      .add("success_rate", static_cast<double>(episodes.truncated) * per_episode, "%.4f")
      .add("policy_loss", stats.loss.policy)
      .add("value_loss", stats.loss.value)
      .add("entropy", stats.loss.entropy)
      .add("approx_kl", stats.loss.approx_kl)
      .add("clip_fraction", stats.loss.clip_fraction, "%.4f")
      .add("grad_norm", stats.grad_norm)
      .add("imitation_coef", stats.imitation_coef, "%.4g")
      .add("imitation_loss", stats.imitation.loss)
      .add("imitation_rms", stats.imitation.rms_error, "%.5f")
      .add("lr_factor", stats.lr_factor, "%.4g");
  if (!stats.choice_counts.empty()) {  // Mixture of Interfaces: the selected levels' shares
    for (size_t k = 0; k < stats.choice_counts.size(); ++k)
      log.add("selected_level" + std::to_string(k + 1),
              stats.decisions ? static_cast<double>(stats.choice_counts[k]) / stats.decisions : 0.0, "%.4f");
    log.add("decisions_per_step", static_cast<double>(stats.decisions) / stats.env_steps, "%.5f")
        .add("option_cost", stats.option_cost, "%.4g");
  }
  return {stats.env_steps, rollout_seconds + update_seconds};
}

void PpoLearner::save(nn::Checkpoint& checkpoint) const {
  ppo_.save_learner(checkpoint);
  env_.save(checkpoint, "env");
}

void PpoLearner::load(const nn::Checkpoint& checkpoint) {
  ppo_.load_learner(checkpoint);
  env_.load(checkpoint, "env");
  ppo_.resume(env_.current());
}

}  // namespace mpyr::rl
