// LatentInterface: prior mean + residual at the level's boundaries, the fused unfolding every
// control step, the teacher's PD mapping.
#include "pyramid/latent_interface.hpp"

#include <cstring>
#include <stdexcept>

namespace mpyr::pyramid {

LatentInterface::LatentInterface(PyramidModel& model, int level, int num_envs, int obs_dim,
                                 rl::PdActionMap map)
    : model_(model),
      level_(level),
      latent_dim_(model.level(level).spec().latent_dim),
      obs_dim_(obs_dim),
      proprio_dim_(model.level(1).spec().proprio_dim),
      map_(std::move(map)),
      runtime_(model, level, num_envs) {
  if (obs_dim_ < proprio_dim_)
    throw std::invalid_argument("LatentInterface: observations of " + std::to_string(obs_dim_) +
                                " columns cannot hold the " + std::to_string(proprio_dim_) +
                                "-d proprioception the decoders read");
  if (map_.size() != model.level(1).spec().output_dim)
    throw std::invalid_argument("LatentInterface: D1 emits " +
                                std::to_string(model.level(1).spec().output_dim) +
                                " actions, the PD map has " + std::to_string(map_.size()));
  proprio_ = nn::Tensor<float>(num_envs, proprio_dim_);
  inputs_ = nn::Tensor<float>(num_envs, proprio_dim_);
  actions_ = nn::Tensor<float>(num_envs, map_.size());
}

void LatentInterface::targets(const float* decisions, const uint8_t* deciding,
                              const float* observations, int num_envs,
                              engine::BatchState<float>& state) {
  if (num_envs != runtime_.num_envs())
    throw std::invalid_argument("LatentInterface: built for " +
                                std::to_string(runtime_.num_envs()) + " envs, stepped with " +
                                std::to_string(num_envs));
  for (int e = 0; e < num_envs; ++e)
    std::memcpy(proprio_.row(e), observations + static_cast<size_t>(e) * obs_dim_,
                sizeof(float) * proprio_dim_);
  // new decisions: z = mu_l(s^p) + dz where the runtime is at a boundary (the env says so)
  deciding_envs_.clear();
  const auto boundary = runtime_.top_boundary();
  for (int e = 0; e < num_envs; ++e) {
    if (boundary[static_cast<size_t>(e)] && !deciding[e])
      throw std::logic_error("LatentInterface: env " + std::to_string(e) + " is at a level-" +
                             std::to_string(level_) + " boundary but takes no decision");
    if (boundary[static_cast<size_t>(e)]) deciding_envs_.push_back(e);
  }
  prior_mean_plus_residual(model_.level(level_), deciding_envs_, proprio_, decisions, latent_dim_,
                           inputs_, runtime_.top_latents());
  runtime_.step(proprio_.data(), actions_.data());
  rl::write_pd_targets(map_, actions_.data(), num_envs, state);
}

void LatentInterface::next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) {
  runtime_.begin_episodes(ended);
  const auto boundary = runtime_.top_boundary();
  std::copy(boundary.begin(), boundary.begin() + num_envs, decision_mask);
}

void LatentInterface::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  runtime_.save(checkpoint, prefix + ".runtime");
}

void LatentInterface::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  runtime_.load(checkpoint, prefix + ".runtime");
}

}  // namespace mpyr::pyramid
