// Level-1 distillation: student rollouts labelled by the teacher, and the VAE update.
#include "pyramid/level1_distillation.hpp"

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

// Random streams of a distillation run, keyed by purpose and counters.
constexpr uint64_t kLatentNoise = 11, kShuffle = 12;

LevelSpec level1_spec(const DistillConfig& config, int obs_dim, int action_dim) {
  LevelSpec spec;
  spec.level = 1;
  spec.horizon = 1;
  spec.phases = 0;
  spec.latent_dim = config.latent_dim;
  spec.output_dim = action_dim;
  spec.proprio_dim = humanoid::kProprioceptionSize;
  spec.goal_dim = obs_dim - spec.proprio_dim;
  spec.logvar_min = config.logvar_min;
  spec.logvar_max = config.logvar_max;
  return spec;
}

PyramidModel level1_model(const DistillConfig& config, const LevelSpec& spec) {
  LatentLevel level1(spec, resolved_sizes(config), config.obs_clip);
  level1.init(config.seed);
  level1.set_matmul_precision(config.matmul_precision);
  PyramidModel model;
  model.add_level(std::move(level1));
  return model;
}

}  // namespace

Level1Distillation::Level1Distillation(rl::HumanoidEnv& env, rl::GaussianPolicy& teacher,
                                       DistillConfig config, nn::Communicator& communicator)
    : DistillationLearner(
          env, config, level1_model(config, level1_spec(config, env.obs_dim(), env.action_dim())),
          communicator),
      teacher_(teacher),
      spec_(model_.level(1).spec()),
      obs_dim_(env.obs_dim()),
      action_dim_(env.action_dim()) {
  if (config_.level != 1)
    throw std::invalid_argument("Level1Distillation: the config is for level " +
                                std::to_string(config_.level));
  if (teacher_.obs_dim() != obs_dim_ || teacher_.action_dim() != action_dim_)
    throw std::invalid_argument(
        "Level1Distillation: the teacher maps " + std::to_string(teacher_.obs_dim()) + " -> " +
        std::to_string(teacher_.action_dim()) + ", the env has " + std::to_string(obs_dim_) +
        " observations and " + std::to_string(action_dim_) + " actions");
  LatentLevel& l = level();

  const int n = num_envs_, d = spec_.latent_dim;
  const int64_t rows = static_cast<int64_t>(config_.horizon) * n;
  const int mb = std::min<int64_t>(config_.minibatch_size, rows);
  for (nn::Mlp<float>* net : {&l.encoder(), &l.prior(), &l.decoder()})
    net->reserve(std::max(n, mb));
  teacher_.reserve(n);
  obs_ = nn::Tensor<float>(rows, obs_dim_);
  labels_ = nn::Tensor<float>(rows, action_dim_);
  noise_ = nn::Tensor<float>(rows, d);
  continues_.assign(static_cast<size_t>(rows), 0);
  continues_next_.assign(static_cast<size_t>(n), 0);
  mean_ = nn::Tensor<float>(n, d);
  log_std_ = nn::Tensor<float>(n, d);
  proprio_ = nn::Tensor<float>(n, spec_.proprio_dim);
  actions_ = nn::Tensor<float>(n, action_dim_);
  runtime_ = std::make_unique<PyramidRuntime>(model_, 1, n);
  mb_obs_ = nn::Tensor<float>(mb, obs_dim_);
  mb_labels_ = nn::Tensor<float>(mb, action_dim_);
  mb_noise_ = nn::Tensor<float>(mb, d);
  mb_continues_.assign(static_cast<size_t>(mb), 0);
}

void Level1Distillation::collect_rollout() {
  begin_rollout();
  rollout_ = {};
  LatentLevel& l = level();
  const int n = num_envs_, d = spec_.latent_dim;
  for (int t = 0; t < config_.horizon; ++t) {
    const size_t base = static_cast<size_t>(t) * n;
    float* obs = obs_.row(static_cast<int64_t>(base));
    const float* raw = current_.observations.data();
    // the teacher labels the state the student is in, from the raw observation
    auto t0 = std::chrono::steady_clock::now();
    teacher_.act_mean(raw, n, labels_.row(static_cast<int64_t>(base)));
    rollout_.teacher_s += rl::seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    l.update_statistics(raw, n, reducer_);  // every rank's rows
    l.normalizer().normalize(raw, obs, n);
    const float* heads = l.encoder().infer(obs, n);
    split_gaussian_head(spec_, heads, n, mean_.data(), log_std_.data());
    float* noise = noise_.row(static_cast<int64_t>(base));
    nn::Random stream(config_.seed, nn::stream_key(kLatentNoise, static_cast<uint64_t>(iteration_),
                                               static_cast<uint64_t>(t)));
    // one stream over the run's envs: this rank's rows start at its first env
    stream.discard_normals(static_cast<uint64_t>(first_env_) * static_cast<uint64_t>(d));
    nn::fill_standard_normal(noise, static_cast<int64_t>(n) * d, stream);
    const nn::DiagGaussian<float> posterior{mean_.data(), log_std_.data(), false, n, d};
    nn::gaussian_sample(posterior, noise, mean_.data());  // in place: z = mu + sigma * eps
    // decoded through the runtime (every env is at a z1 boundary every step)
    std::memcpy(runtime_->top_latents(), mean_.data(), sizeof(float) * static_cast<size_t>(n) * d);
    for (int e = 0; e < n; ++e)
      std::memcpy(proprio_.row(e), raw + static_cast<size_t>(e) * obs_dim_,
                  sizeof(float) * spec_.proprio_dim);
    runtime_->step(proprio_.data(), actions_.data());
    rollout_.student_s += rl::seconds_since(t0);

    const float* label = labels_.row(static_cast<int64_t>(base));
    for (int e = 0; e < n; ++e) {
      double squared = 0.0;
      for (int u = 0; u < action_dim_; ++u) {
        const double diff = actions_.row(e)[u] - label[static_cast<size_t>(e) * action_dim_ + u];
        squared += diff * diff;
      }
      rollout_.action_error_sum += std::sqrt(squared);
      continues_[base + e] = t > 0 && continues_next_[static_cast<size_t>(e)];
    }
    current_ = env_.step(actions_.data());
    for (int e = 0; e < n; ++e) {
      const size_t i = static_cast<size_t>(e);
      continues_next_[i] = !(current_.terminated[i] || current_.truncated[i]);
      rollout_.reward_sum += current_.rewards[i];
    }
  }
  double sums[2] = {rollout_.reward_sum, rollout_.action_error_sum};
  reducer_.sum(std::span<double>(sums));
  rollout_.reward_sum = sums[0];
  rollout_.action_error_sum = sums[1];
}

DistillUpdateStats Level1Distillation::update() {
  DistillUpdateStats stats = scheduled_stats();
  const VaeWeights step_weights = weights(stats);
  const int n = num_envs_, d = spec_.latent_dim, horizon = config_.horizon;
  const int minibatches = minibatch_count();
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    shuffle_envs(kShuffle, epoch);
    for (int mb = 0; mb < minibatches; ++mb) {
      const auto [first, last] = minibatch_envs(mb, minibatches);
      const std::vector<int>& envs = local_envs(first, last);  // this rank's, in order
      const int count = static_cast<int>(envs.size());
      const int batch = count * horizon;
      // rows env-major in time order: row k * horizon + t is step t of the k-th env
#pragma omp parallel for schedule(static) if (static_cast <int64_t>(batch) * obs_dim_ > (1 << 18))
      for (int k = 0; k < count; ++k) {
        const int e = envs[static_cast<size_t>(k)];
        for (int t = 0; t < horizon; ++t) {
          const int64_t src = static_cast<int64_t>(t) * n + e,
                        dst = static_cast<int64_t>(k) * horizon + t;
          std::memcpy(mb_obs_.row(dst), obs_.row(src), sizeof(float) * obs_dim_);
          std::memcpy(mb_labels_.row(dst), labels_.row(src), sizeof(float) * action_dim_);
          std::memcpy(mb_noise_.row(dst), noise_.row(src), sizeof(float) * d);
          mb_continues_[static_cast<size_t>(dst)] = continues_[static_cast<size_t>(src)];
        }
      }
      VaeMinibatch minibatch;
      minibatch.blocks = minibatch.children = batch;  // at level 1 a step is its own child
      minibatch.encoder_inputs = mb_obs_.data();
      minibatch.noise = mb_noise_.data();
      minibatch.continues = mb_continues_.data();
      minibatch.targets = mb_labels_.data();
      stats.add(trainer_->step(minibatch, step_weights));
    }
  }
  stats.finish();
  ++iteration_;
  return stats;
}

void Level1Distillation::log_rollout(rl::LogLine& log) const {
  const double steps = static_cast<double>(config_.horizon) * global_envs_;
  log.add("teacher_s", rollout_.teacher_s, "%.4f")
      .add("student_s", rollout_.student_s, "%.4f")
      .add("rollout_action_error", rollout_.action_error_sum / steps);
}

}  // namespace mpyr::pyramid
