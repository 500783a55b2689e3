// LevelController: the top latent at boundaries, then the fused pass.
#include "pyramid/level_controller.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "nn/gaussian.hpp"
#include "nn/random.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::pyramid {

LevelController::LevelController(PyramidModel& model, int level, LatentChoice choice, uint64_t seed)
    : model_(model), level_(level), choice_(choice), seed_(seed) {
  if (level < 1 || level > model.num_levels())
    throw std::invalid_argument("LevelController: level " + std::to_string(level) +
                                " of a pyramid with " + std::to_string(model.num_levels()) +
                                " level(s)");
}

void LevelController::ensure_runtime(int num_envs) {
  if (runtime_ && runtime_->num_envs() == num_envs) return;
  runtime_ = std::make_unique<PyramidRuntime>(model_, level_, num_envs);
  const LevelSpec& spec = model_.level(level_).spec();
  proprio_ = nn::Tensor<float>(num_envs, spec.proprio_dim);
  goals_ = nn::Tensor<float>(num_envs, spec.goal_dim);
  inputs_ = nn::Tensor<float>(num_envs, spec.encoder_input());
  mean_ = nn::Tensor<float>(num_envs, spec.latent_dim);
  log_std_ = nn::Tensor<float>(num_envs, spec.latent_dim);
  noise_ = nn::Tensor<float>(num_envs, spec.latent_dim);
  if (!pending_starts_.empty() && static_cast<int>(pending_starts_.size()) == num_envs)
    runtime_->begin_episodes(pending_starts_.data());
  pending_starts_.clear();
}

void LevelController::begin_episodes(const uint8_t* started, int num_envs) {
  if (runtime_ && runtime_->num_envs() == num_envs) {
    runtime_->begin_episodes(started);
  } else {
    pending_starts_.assign(started, started + num_envs);  // every env starts a block anyway
  }
}

void LevelController::choose_latents(const float* observations, int num_envs) {
  LatentLevel& level = model_.level(level_);
  const LevelSpec& spec = level.spec();
  const int obs_width = spec.proprio_dim + kReferenceColumns;
  deciding_.clear();
  const auto boundary = runtime_->top_boundary();
  for (int e = 0; e < num_envs; ++e)
    if (boundary[static_cast<size_t>(e)]) deciding_.push_back(e);
  const int rows = static_cast<int>(deciding_.size());
  if (rows == 0) return;
  const int d = spec.latent_dim;
  const float* heads = nullptr;
  if (choice_ == LatentChoice::PriorSample || choice_ == LatentChoice::PriorMean) {
    // The prior reads rows of proprio_dim packed one after another (not inputs_'s wider rows).
    for (int i = 0; i < rows; ++i)
      std::memcpy(inputs_.data() + static_cast<size_t>(i) * spec.proprio_dim,
                  proprio_.row(deciding_[static_cast<size_t>(i)]), sizeof(float) * spec.proprio_dim);
    level.proprio_normalizer().normalize(inputs_.data(), inputs_.data(), rows);
    heads = level.prior().infer(inputs_.data(), rows);
  } else {
    const bool next_frame_goal = spec.goal_offsets.size() == 1 && spec.goal_offsets[0] == 1;
    if (!next_frame_goal) {
      if (task_ == nullptr)
        throw std::logic_error("LevelController: level " + std::to_string(level_) +
                               " reads future reference frames; attach_task() first");
      task_->future_reference_observations(*state_, spec.goal_offsets,
                                           runtime_->top_boundary().data(), goals_.data());
    }
    for (int i = 0; i < rows; ++i) {
      const int e = deciding_[static_cast<size_t>(i)];
      float* row = inputs_.row(i);
      std::memcpy(row, observations + static_cast<size_t>(e) * obs_width,
                  sizeof(float) * spec.proprio_dim);
      const float* goal = next_frame_goal
                              ? observations + static_cast<size_t>(e) * obs_width + spec.proprio_dim
                              : goals_.row(e);
      std::memcpy(row + spec.proprio_dim, goal, sizeof(float) * spec.goal_dim);
    }
    level.normalizer().normalize(inputs_.data(), inputs_.data(), rows);
    heads = level.encoder().infer(inputs_.data(), rows);
  }
  split_gaussian_head(spec, heads, rows, mean_.data(), log_std_.data());
  if (choice_ == LatentChoice::PosteriorSample || choice_ == LatentChoice::PriorSample) {
    nn::Random stream(seed_, calls_);
    nn::fill_standard_normal(noise_.data(), static_cast<int64_t>(rows) * d, stream);
    const nn::DiagGaussian<float> gaussian{mean_.data(), log_std_.data(), false, rows, d};
    nn::gaussian_sample(gaussian, noise_.data(), mean_.data());
  }
  float* top = runtime_->top_latents();
  for (int i = 0; i < rows; ++i)
    std::memcpy(top + static_cast<size_t>(deciding_[static_cast<size_t>(i)]) * d, mean_.row(i),
                sizeof(float) * d);
}

void LevelController::act(const float* observations, int num_envs, float* actions) {
  ensure_runtime(num_envs);
  const LevelSpec& spec = model_.level(level_).spec();
  const int obs_width = spec.proprio_dim + kReferenceColumns;
  for (int e = 0; e < num_envs; ++e)
    std::memcpy(proprio_.row(e), observations + static_cast<size_t>(e) * obs_width,
                sizeof(float) * spec.proprio_dim);
  choose_latents(observations, num_envs);
  ++calls_;
  runtime_->step(proprio_.data(), actions);
}

}  // namespace mpyr::pyramid
