// DistillationLearner: iteration timing and log, checkpoint, env order.
#include "pyramid/distillation_learner.hpp"

#include <algorithm>
#include <chrono>

#include "nn/random.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::pyramid {
void DistillUpdateStats::add(const VaeStepTerms& terms) {
  reconstruction += terms.reconstruction;
  kl += terms.kl;
  ar1 += terms.ar1;
  grad_norm += terms.grad_norm;
  action += terms.action;
  ++minibatches;
}

void DistillUpdateStats::finish() {
  const double w = minibatches ? 1.0 / minibatches : 0.0;
  reconstruction *= w;
  kl *= w;
  ar1 *= w;
  grad_norm *= w;
  action *= w;
}

DistillationLearner::DistillationLearner(rl::HumanoidEnv& env, DistillConfig config,
                                         PyramidModel model, nn::Communicator& communicator)
    : env_(env),
      config_(std::move(config)),
      model_(std::move(model)),
      reducer_(communicator),
      num_envs_(env.num_envs()) {
  const auto counts = reducer_.counts(num_envs_);
  global_envs_ = static_cast<int>(nn::total_count(counts));
  first_env_ = static_cast<int>(nn::offset_of_rank(counts, reducer_.rank()));
  std::vector<LatentLevel*> frozen_path;  // the levels below the trained one, top down
  for (int l = model_.num_levels() - 1; l >= 1; --l) frozen_path.push_back(&model_.level(l));
  trainer_ = std::make_unique<VaeTrainer>(trained_level(), std::move(frozen_path), communicator);
  env_order_.resize(static_cast<size_t>(global_envs_));
}

const rl::VecEnvStep& DistillationLearner::begin_rollout() {
  if (!started_) {
    current_ = env_.reset(config_.seed);
    started_ = true;
  }
  return current_;
}

DistillUpdateStats DistillationLearner::scheduled_stats() const {
  DistillUpdateStats stats;
  stats.lr = config_.lr.value(iteration_);
  stats.kl_weight = config_.kl_weight.value(iteration_);
  return stats;
}

VaeWeights DistillationLearner::weights(const DistillUpdateStats& scheduled) const {
  VaeWeights w;
  w.lr = scheduled.lr;
  w.kl = scheduled.kl_weight;
  w.ar1 = config_.ar1_weight;
  w.ar1_phi = config_.ar1_phi;
  w.max_grad_norm = config_.max_grad_norm;
  w.action = config_.action_weight;
  return w;
}

void DistillationLearner::shuffle_envs(uint64_t purpose, int epoch) {
  if (epoch == 0)
    for (int e = 0; e < global_envs_; ++e) env_order_[static_cast<size_t>(e)] = e;
  nn::Random shuffle(config_.seed,
                     nn::stream_key(purpose, static_cast<uint64_t>(iteration_), static_cast<uint64_t>(epoch)));
  for (int i = global_envs_ - 1; i > 0; --i)  // Fisher-Yates: same seed, same minibatches
    std::swap(env_order_[static_cast<size_t>(i)],
              env_order_[shuffle.next_u64() % static_cast<uint64_t>(i + 1)]);
}

int DistillationLearner::minibatch_count() const {
  const int envs_per_minibatch =
      std::max(1, std::min(global_envs_, config_.minibatch_size / config_.horizon));
  return (global_envs_ + envs_per_minibatch - 1) / envs_per_minibatch;
}

std::pair<int, int> DistillationLearner::minibatch_envs(int mb, int minibatches) const {
  return {static_cast<int>(static_cast<int64_t>(global_envs_) * mb / minibatches),
          static_cast<int>(static_cast<int64_t>(global_envs_) * (mb + 1) / minibatches)};
}

const std::vector<int>& DistillationLearner::local_envs(int first, int last) {
  local_envs_.clear();
  for (int k = first; k < last; ++k) {
    const int e = env_order_[static_cast<size_t>(k)] - first_env_;
    if (e >= 0 && e < num_envs_) local_envs_.push_back(e);
  }
  return local_envs_;
}

rl::IterationResult DistillationLearner::iterate(rl::LogLine& log, bool /*last*/) {
  env_.clear_episode_stats();
  const double physics_before = env_.physics_seconds(), task_before = env_.task_seconds();
  auto t0 = std::chrono::steady_clock::now();
  collect_rollout();
  const double rollout_seconds = rl::seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const DistillUpdateStats stats = update();
  const double update_seconds = rl::seconds_since(t0);
  const double steps = static_cast<double>(config_.horizon) * global_envs_;
  const rl::HumanoidEnv::EpisodeStats episodes =
      rl::episodes_over_ranks(env_.episode_stats(), reducer_.communicator());
  const double per_episode = episodes.episodes ? 1.0 / static_cast<double>(episodes.episodes) : 0.0;
  log.add("simulation_s", env_.physics_seconds() - physics_before, "%.4f")
      .add("task_s", env_.task_seconds() - task_before, "%.4f");
  log_rollout(log);
  log.add("update_s", update_seconds, "%.4f")
      .add("reconstruction", stats.reconstruction)
      .add("kl", stats.kl)
      .add("ar1", stats.ar1)
      .add("kl_weight", stats.kl_weight)
      .add("lr", stats.lr)
      .add("grad_norm", stats.grad_norm)
      .add("action_term", stats.action)
      .add("mean_reward", rollout_reward_sum() / steps, "%.6f")
      .add_count("episodes", episodes.episodes)
      .add("mean_episode_length", episodes.length_sum * per_episode, "%.3f")
      .add_count("terminated", episodes.terminated)
      .add_count("truncated", episodes.truncated)
      .add_count("flagged", episodes.flagged)
      // episodes that ended without failing (clip end or episode cap) over all that ended
      .add("success_rate", static_cast<double>(episodes.truncated) * per_episode, "%.4f");
  return {static_cast<int64_t>(steps), rollout_seconds + update_seconds};
}

void DistillationLearner::save(nn::Checkpoint& checkpoint) const {
  model_.save(checkpoint);
  trainer_->save(checkpoint, "distill");
  const double iteration = static_cast<double>(iteration_);
  checkpoint.put("distill.iteration", {1}, std::span<const double>(&iteration, 1));
  env_.save(checkpoint, "env");
}

void DistillationLearner::load(const nn::Checkpoint& checkpoint) {
  for (int l = 1; l <= model_.num_levels(); ++l)
    model_.level(l).load_into(checkpoint, PyramidModel::level_prefix(l));
  trainer_->load(checkpoint, "distill");
  double iteration = 0.0;
  checkpoint.get("distill.iteration", {1}, std::span<double>(&iteration, 1));
  iteration_ = static_cast<int64_t>(iteration);
  env_.load(checkpoint, "env");
  current_ = env_.current();
  started_ = true;
}

}  // namespace mpyr::pyramid
