// Distillation of a temporal level: student rollouts through the runtime, lower-level targets, and
// the block-wise VAE update.
#include "pyramid/level_distillation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "humanoid/tracking.hpp"
#include "nn/gaussian.hpp"
#include "nn/random.hpp"
#include "nn/state_io.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::pyramid {
namespace {

constexpr uint64_t kLatentNoise = 21, kShuffle = 22;

LevelSpec temporal_spec(const DistillConfig& config, const LatentLevel& below) {
  static constexpr int kHorizon[4] = {0, 1, 5, 10};
  LevelSpec spec;
  spec.level = config.level;
  spec.horizon = kHorizon[config.level];
  spec.phases = spec.horizon / below.spec().horizon;
  spec.latent_dim = config.latent_dim;
  spec.output_dim = below.spec().latent_dim;
  spec.proprio_dim = below.spec().proprio_dim;
  spec.goal_offsets = config.goal_offsets;
  spec.goal_dim = static_cast<int>(config.goal_offsets.size()) * kReferenceColumns;
  spec.logvar_min = config.logvar_min;
  spec.logvar_max = config.logvar_max;
  return spec;
}

// The frozen levels with a freshly initialised level config.level on top.
PyramidModel with_trained_level(PyramidModel lower, const DistillConfig& config) {
  const int level = config.level;
  if (level < 2 || level > 3)
    throw std::invalid_argument("LevelDistillation: level " + std::to_string(level) + " (2 or 3)");
  if (lower.num_levels() != level - 1)
    throw std::invalid_argument("LevelDistillation: level " + std::to_string(level) +
                                " needs the frozen levels 1.." + std::to_string(level - 1) +
                                ", the pyramid has " + std::to_string(lower.num_levels()));
  LatentLevel trained(temporal_spec(config, lower.level(level - 1)), resolved_sizes(config),
                      config.obs_clip);
  trained.init(config.seed);
  trained.set_matmul_precision(config.matmul_precision);
  lower.add_level(std::move(trained));
  return lower;
}

}  // namespace

LevelDistillation::LevelDistillation(rl::HumanoidEnv& env, rl::TrackingTask& task,
                                     PyramidModel lower, DistillConfig config,
                                     rl::GaussianPolicy* teacher, nn::Communicator& communicator)
    : DistillationLearner(env, config, with_trained_level(std::move(lower), config),
                          communicator),
      task_(task),
      teacher_(teacher),
      level_(config.level),
      obs_dim_(env.obs_dim()) {
  if (config_.action_weight > 0.0 && teacher_ == nullptr)
    throw std::invalid_argument("LevelDistillation: action_weight > 0 needs the teacher");
  if (obs_dim_ != humanoid::kTrackingObservationSize)
    throw std::invalid_argument(
        "LevelDistillation: the env's observations are not tracking observations");
  LatentLevel& l = level();
  if (config_.horizon % l.spec().horizon != 0)
    throw std::invalid_argument(
        "LevelDistillation: rollouts of " + std::to_string(config_.horizon) +
        " steps are not whole blocks of " + std::to_string(l.spec().horizon));
  runtime_ = std::make_unique<PyramidRuntime>(model_, level_, num_envs_);
  const int n = num_envs_;
  proprio_ = nn::Tensor<float>(n, l.spec().proprio_dim);
  actions_ = nn::Tensor<float>(n, env.action_dim());
  open_block_.assign(static_cast<size_t>(n), -1);
  open_child_.assign(static_cast<size_t>(n), -1);
  mask_.assign(static_cast<size_t>(n), 0);
  env_blocks_.resize(static_cast<size_t>(n));
}

void LevelDistillation::encoder_inputs(int level_index, const float* observations,
                                       const uint8_t* mask, nn::Tensor<float>& rows,
                                       std::vector<int>& envs) {
  const LevelSpec& spec = model_.level(level_index).spec();
  envs.clear();
  for (int e = 0; e < num_envs_; ++e)
    if (mask[e]) envs.push_back(e);
  rows.resize(static_cast<int64_t>(envs.size()), spec.encoder_input());
  const bool next_frame_goal = spec.goal_offsets.size() == 1 && spec.goal_offsets[0] == 1;
  if (!next_frame_goal) {
    goals_.resize(num_envs_, spec.goal_dim);
    task_.future_reference_observations(env_.state(), spec.goal_offsets, mask, goals_.data());
  }
  for (size_t i = 0; i < envs.size(); ++i) {
    const int e = envs[i];
    float* row = rows.row(static_cast<int64_t>(i));
    const float* obs = observations + static_cast<size_t>(e) * obs_dim_;
    std::memcpy(row, obs, sizeof(float) * spec.proprio_dim);
    std::memcpy(row + spec.proprio_dim, next_frame_goal ? obs + spec.proprio_dim : goals_.row(e),
                sizeof(float) * spec.goal_dim);
  }
}

void LevelDistillation::collect_rollout() {
  begin_rollout();
  rollout_ = {};
  blocks_.clear();
  child_block_.clear();
  child_phase_.clear();
  block_inputs_.clear();
  block_noise_.clear();
  child_proprio_.clear();
  child_targets_.clear();
  child_proprio1_.clear();
  child_actions_.clear();
  action_proprio2_.clear();
  action_child_.clear();
  action_phase_.clear();
  LatentLevel& l = level();
  const LevelSpec& spec = l.spec();
  LatentLevel& below = model_.level(level_ - 1);
  const int n = num_envs_, d = spec.latent_dim, target_dim = spec.output_dim, p = spec.proprio_dim;
  const int child_h = spec.child_horizon();
  // every env begins a block with the rollout; none continues one from the last rollout
  std::vector<uint8_t> all(static_cast<size_t>(n), 1);
  runtime_->begin_episodes(all.data());
  std::vector<uint8_t> has_previous(static_cast<size_t>(n), 0);
  std::vector<float> normalized_proprio(static_cast<size_t>(p));
  for (int t = 0; t < config_.horizon; ++t) {
    const float* obs = current_.observations.data();
    for (int e = 0; e < n; ++e)
      std::memcpy(proprio_.row(e), obs + static_cast<size_t>(e) * obs_dim_, sizeof(float) * p);

    // new blocks: z_L ~ q_L at the envs' boundaries
    auto t0 = std::chrono::steady_clock::now();
    const auto boundary = runtime_->top_boundary();
    std::copy(boundary.begin(), boundary.end(), mask_.begin());
    encoder_inputs(level_, obs, mask_.data(), inputs_, envs_);
    const int k = static_cast<int>(envs_.size());
    // every rank's new blocks (a collective: every rank, with or without blocks of its own)
    const int64_t offset =
        nn::offset_of_rank(l.update_statistics(inputs_.data(), k, reducer_), reducer_.rank());
    if (k > 0) {
      l.normalizer().normalize(inputs_.data(), inputs_.data(), k);
      const float* heads = l.encoder().infer(inputs_.data(), k);
      mean_.resize(k, d);
      log_std_.resize(k, d);
      noise_.resize(k, d);
      split_gaussian_head(spec, heads, k, mean_.data(), log_std_.data());
      nn::Random stream(config_.seed, nn::stream_key(kLatentNoise, static_cast<uint64_t>(iteration_),
                                                 static_cast<uint64_t>(t)));
      // one stream over the step's blocks of every rank: this rank's after those of the ranks before
      stream.discard_normals(static_cast<uint64_t>(offset) * static_cast<uint64_t>(d));
      nn::fill_standard_normal(noise_.data(), static_cast<int64_t>(k) * d, stream);
      const nn::DiagGaussian<float> posterior{mean_.data(), log_std_.data(), false, k, d};
      nn::gaussian_sample(posterior, noise_.data(), mean_.data());
      float* top = runtime_->top_latents();
      for (int i = 0; i < k; ++i) {
        const int e = envs_[static_cast<size_t>(i)];
        const int index = static_cast<int>(blocks_.size());
        blocks_.push_back({e, has_previous[static_cast<size_t>(e)] != 0});
        has_previous[static_cast<size_t>(e)] = 1;
        open_block_[static_cast<size_t>(e)] = index;
        block_inputs_.insert(block_inputs_.end(), inputs_.row(i),
                             inputs_.row(i) + spec.encoder_input());
        block_noise_.insert(block_noise_.end(), noise_.row(i), noise_.row(i) + d);
        std::memcpy(top + static_cast<size_t>(e) * d, mean_.row(i), sizeof(float) * d);
      }
    }
    rollout_.student_s += rl::seconds_since(t0);

    // targets at the child boundaries: the frozen level below's encoder mean
    t0 = std::chrono::steady_clock::now();
    for (int e = 0; e < n; ++e)
      mask_[static_cast<size_t>(e)] = runtime_->block_step(e) % child_h == 0;
    std::vector<int> child_envs;
    encoder_inputs(level_ - 1, obs, mask_.data(), target_rows_, child_envs);
    const int c = static_cast<int>(child_envs.size());
    below.normalizer().normalize(target_rows_.data(), target_rows_.data(), c);
    const float* below_heads = below.encoder().infer(target_rows_.data(), c);
    for (int i = 0; i < c; ++i) {
      const int e = child_envs[static_cast<size_t>(i)];
      child_block_.push_back(open_block_[static_cast<size_t>(e)]);
      child_phase_.push_back(runtime_->block_step(e) / child_h);
      child_targets_.insert(
          child_targets_.end(), below_heads + static_cast<size_t>(i) * 2 * target_dim,
          below_heads + static_cast<size_t>(i) * 2 * target_dim + target_dim);  // the mean half
      l.proprio_normalizer().normalize(proprio_.row(e), normalized_proprio.data(), 1);
      child_proprio_.insert(child_proprio_.end(), normalized_proprio.begin(),
                            normalized_proprio.end());
    }
    if (config_.action_weight > 0.0) {
      // the action term's rows: level 2 labels its children (every step), level 3 every step of
      // every env, under the child (level-2 block) it belongs to
      if (level_ == 3) {
        for (int i = 0; i < c; ++i)
          open_child_[static_cast<size_t>(child_envs[static_cast<size_t>(i)])] =
              static_cast<int>(child_block_.size()) - c + i;
        action_envs_.resize(static_cast<size_t>(n));
        for (int e = 0; e < n; ++e) action_envs_[static_cast<size_t>(e)] = e;
      } else {
        action_envs_ = child_envs;
      }
      const int a = static_cast<int>(action_envs_.size());
      const size_t actions = static_cast<size_t>(env_.action_dim());
      teacher_obs_.resize(a, obs_dim_);
      for (int i = 0; i < a; ++i) {
        const int e = action_envs_[static_cast<size_t>(i)];
        std::memcpy(teacher_obs_.row(i), obs + static_cast<size_t>(e) * obs_dim_,
                    sizeof(float) * obs_dim_);
        model_.level(1).proprio_normalizer().normalize(proprio_.row(e), normalized_proprio.data(),
                                                       1);
        child_proprio1_.insert(child_proprio1_.end(), normalized_proprio.begin(),
                               normalized_proprio.end());
        if (level_ == 3) {
          model_.level(2).proprio_normalizer().normalize(proprio_.row(e), normalized_proprio.data(), 1);
          action_proprio2_.insert(action_proprio2_.end(), normalized_proprio.begin(), normalized_proprio.end());
          action_child_.push_back(open_child_[static_cast<size_t>(e)]);
          action_phase_.push_back(runtime_->block_step(e) % child_h);
        }
      }
      if (a > 0) {
        const size_t first = child_actions_.size();
        child_actions_.resize(first + static_cast<size_t>(a) * actions);
        teacher_->act_mean(teacher_obs_.data(), a, child_actions_.data() + first);
      }
    }
    rollout_.targets_s += rl::seconds_since(t0);

    // the student's path: z_L -> D_L -> ... -> D_1 -> PD targets
    t0 = std::chrono::steady_clock::now();
    runtime_->step(proprio_.data(), actions_.data());
    const float* decoded = runtime_->latents(level_ - 1);
    const size_t first_target = child_targets_.size() - static_cast<size_t>(c) * target_dim;
    for (int i = 0; i < c; ++i) {
      const int e = child_envs[static_cast<size_t>(i)];
      double squared = 0.0;
      for (int j = 0; j < target_dim; ++j) {
        const double diff = decoded[static_cast<size_t>(e) * target_dim + j] -
                            child_targets_[first_target + static_cast<size_t>(i) * target_dim + j];
        squared += diff * diff;
      }
      rollout_.target_error_sum += std::sqrt(squared);
    }
    rollout_.student_s += rl::seconds_since(t0);
    current_ = env_.step(actions_.data());
    for (int e = 0; e < n; ++e) {
      const size_t i = static_cast<size_t>(e);
      const bool ended = current_.terminated[i] || current_.truncated[i];
      mask_[i] = ended;
      if (ended) has_previous[i] = 0;  // the next block begins an episode
      rollout_.reward_sum += current_.rewards[i];
    }
    runtime_->begin_episodes(mask_.data());
  }
  double sums[4] = {rollout_.reward_sum, rollout_.target_error_sum,
                    static_cast<double>(child_block_.size()), static_cast<double>(blocks_.size())};
  reducer_.sum(std::span<double>(sums));
  rollout_.reward_sum = sums[0];
  rollout_.target_error_sum = sums[1];
  rollout_.children = static_cast<int64_t>(sums[2]);
  rollout_.blocks = static_cast<int64_t>(sums[3]);
}

DistillUpdateStats LevelDistillation::update() {
  DistillUpdateStats stats = scheduled_stats();
  const VaeWeights step_weights = weights(stats);
  const LevelSpec& spec = level().spec();
  const int d = spec.latent_dim, out = spec.output_dim, p = spec.proprio_dim;
  const int in_width = spec.encoder_input();
  for (auto& list : env_blocks_) list.clear();
  for (size_t b = 0; b < blocks_.size(); ++b)
    env_blocks_[static_cast<size_t>(blocks_[b].env)].push_back(static_cast<int>(b));
  std::vector<std::vector<int>> block_children(blocks_.size());
  for (size_t c = 0; c < child_block_.size(); ++c)
    block_children[static_cast<size_t>(child_block_[c])].push_back(static_cast<int>(c));
  std::vector<std::vector<int>> child_steps(level_ == 3 ? child_block_.size() : 0);  // level 3's action rows
  for (size_t r = 0; r < action_child_.size(); ++r)
    child_steps[static_cast<size_t>(action_child_[r])].push_back(static_cast<int>(r));

  const int minibatches = minibatch_count();
  std::vector<int> mb_blocks, mb_children, mb_phase, mb_action_rows;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    shuffle_envs(kShuffle, epoch);
    for (int mb = 0; mb < minibatches; ++mb) {
      const auto [first, last] = minibatch_envs(mb, minibatches);
      // the minibatch's envs' blocks in time order, each followed in the child lists by its
      // children
      mb_blocks.clear();
      mb_children.clear();
      mb_child_block_.clear();
      mb_phase.clear();
      for (const int e : local_envs(first, last))  // this rank's envs of the minibatch, in order
        for (const int b : env_blocks_[static_cast<size_t>(e)]) {
          for (const int c : block_children[static_cast<size_t>(b)]) {
            mb_children.push_back(c);
            mb_child_block_.push_back(static_cast<int>(mb_blocks.size()));
            mb_phase.push_back(child_phase_[static_cast<size_t>(c)]);
          }
          mb_blocks.push_back(b);
        }
      const int rows = static_cast<int>(mb_blocks.size());
      const int children = static_cast<int>(mb_children.size());
      // a minibatch without blocks on any rank is skipped by every rank
      if (reducer_.distributed() ? nn::total_count(reducer_.counts(rows)) == 0 : rows == 0) continue;
      mb_inputs_.resize(rows, in_width);
      mb_noise_.resize(rows, d);
      mb_proprio_.resize(children, p);
      mb_targets_.resize(children, out);
      mb_continues_.assign(static_cast<size_t>(rows), 0);
      for (int r = 0; r < rows; ++r) {
        const size_t b = static_cast<size_t>(mb_blocks[static_cast<size_t>(r)]);
        std::memcpy(mb_inputs_.row(r), block_inputs_.data() + b * in_width,
                    sizeof(float) * in_width);
        std::memcpy(mb_noise_.row(r), block_noise_.data() + b * d, sizeof(float) * d);
        mb_continues_[static_cast<size_t>(r)] = blocks_[b].continues;
      }
      const bool action_term = config_.action_weight > 0.0;
      const size_t actions = static_cast<size_t>(env_.action_dim());
      // the action rows: level 2's are its children; level 3's the steps of each child
      mb_action_parent_.clear();
      mb_action_phase_.clear();
      mb_action_rows.clear();  // level 3: the rows' indices in the rollout
      if (action_term && level_ == 3) {
        for (int i = 0; i < children; ++i)
          for (const int r : child_steps[static_cast<size_t>(mb_children[static_cast<size_t>(i)])]) {
            mb_action_parent_.push_back(i);
            mb_action_phase_.push_back(action_phase_[static_cast<size_t>(r)]);
            mb_action_rows.push_back(r);
          }
      }
      const int action_rows = level_ == 3 ? static_cast<int>(mb_action_parent_.size()) : children;
      if (action_term) {
        mb_proprio1_.resize(action_rows, p);
        mb_actions_.resize(action_rows, static_cast<int64_t>(actions));
        if (level_ == 3) mb_proprio2_.resize(action_rows, p);
      }
      for (int i = 0; i < children; ++i) {
        const size_t c = static_cast<size_t>(mb_children[static_cast<size_t>(i)]);
        std::memcpy(mb_proprio_.row(i), child_proprio_.data() + c * p, sizeof(float) * p);
        std::memcpy(mb_targets_.row(i), child_targets_.data() + c * out, sizeof(float) * out);
      }
      for (int i = 0; action_term && i < action_rows; ++i) {
        // level 2: row i is child i; level 3: the step's global row
        const size_t r = static_cast<size_t>(level_ == 3 ? mb_action_rows[static_cast<size_t>(i)]
                                                         : mb_children[static_cast<size_t>(i)]);
        std::memcpy(mb_proprio1_.row(i), child_proprio1_.data() + r * p, sizeof(float) * p);
        std::memcpy(mb_actions_.row(i), child_actions_.data() + r * actions, sizeof(float) * actions);
        if (level_ != 3) continue;
        std::memcpy(mb_proprio2_.row(i), action_proprio2_.data() + r * p, sizeof(float) * p);
      }
      VaeMinibatch minibatch;
      minibatch.blocks = rows;
      minibatch.children = children;
      minibatch.encoder_inputs = mb_inputs_.data();
      minibatch.noise = mb_noise_.data();
      minibatch.continues = mb_continues_.data();
      minibatch.child_block = mb_child_block_.data();
      minibatch.child_proprio = mb_proprio_.data();
      minibatch.child_phase = mb_phase.data();
      minibatch.targets = mb_targets_.data();
      if (action_term) {
        minibatch.action_proprio1 = mb_proprio1_.data();
        minibatch.action_targets = mb_actions_.data();
        if (level_ == 3) {
          minibatch.action_rows = action_rows;
          minibatch.action_parent = mb_action_parent_.data();
          minibatch.action_phase = mb_action_phase_.data();
          minibatch.action_proprio2 = mb_proprio2_.data();
        }
      }
      stats.add(trainer_->step(minibatch, step_weights));
    }
  }
  stats.finish();
  ++iteration_;
  return stats;
}

void LevelDistillation::log_rollout(rl::LogLine& log) const {
  log.add("targets_s", rollout_.targets_s, "%.4f")
      .add("student_s", rollout_.student_s, "%.4f")
      .add("rollout_target_error",
           rollout_.children ? rollout_.target_error_sum / rollout_.children : 0.0)
      .add_count("blocks", rollout_.blocks);
}

}  // namespace mpyr::pyramid
