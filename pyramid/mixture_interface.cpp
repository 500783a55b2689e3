// MixtureInterface: the chosen level's prior mean plus its residual at each option boundary, the
// fused unfolding of every env's option each control step, the teacher's PD mapping.
#include "pyramid/mixture_interface.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace mpyr::pyramid {

MixtureInterface::MixtureInterface(PyramidModel& model, int num_envs, int obs_dim,
                                   rl::PdActionMap map)
    : model_(model),
      top_(model.num_levels()),
      latent_dim_(model.level(1).spec().latent_dim),
      obs_dim_(obs_dim),
      proprio_dim_(model.level(1).spec().proprio_dim),
      map_(std::move(map)),
      runtime_(model, model.num_levels(), num_envs) {
  if (top_ < 2)
    throw std::invalid_argument("MixtureInterface: a choice of interfaces needs a pyramid of 2 or "
                                "more levels, this one has " + std::to_string(top_));
  for (int l = 2; l <= top_; ++l)
    if (model.level(l).spec().latent_dim != latent_dim_)
      throw std::invalid_argument("MixtureInterface: the levels' latents differ in width (z1 " +
                                  std::to_string(latent_dim_) + ", z" + std::to_string(l) + " " +
                                  std::to_string(model.level(l).spec().latent_dim) + ")");
  if (obs_dim_ < proprio_dim_)
    throw std::invalid_argument("MixtureInterface: observations of " + std::to_string(obs_dim_) +
                                " columns cannot hold the " + std::to_string(proprio_dim_) +
                                "-d proprioception the decoders read");
  if (map_.size() != model.level(1).spec().output_dim)
    throw std::invalid_argument("MixtureInterface: D1 emits " +
                                std::to_string(model.level(1).spec().output_dim) +
                                " actions, the PD map has " + std::to_string(map_.size()));
  deciding_.resize(static_cast<size_t>(top_ + 1));
  options_started_.assign(static_cast<size_t>(top_ + 1), 0);
  proprio_ = nn::Tensor<float>(num_envs, proprio_dim_);
  inputs_ = nn::Tensor<float>(num_envs, proprio_dim_);
  actions_ = nn::Tensor<float>(num_envs, map_.size());
}

void MixtureInterface::targets(const float* decisions, const uint8_t* deciding,
                               const float* observations, int num_envs,
                               engine::BatchState<float>& state) {
  if (num_envs != runtime_.num_envs())
    throw std::invalid_argument("MixtureInterface: built for " +
                                std::to_string(runtime_.num_envs()) + " envs, stepped with " +
                                std::to_string(num_envs));
  for (int e = 0; e < num_envs; ++e)
    std::memcpy(proprio_.row(e), observations + static_cast<size_t>(e) * obs_dim_,
                sizeof(float) * proprio_dim_);
  // new options where an env's block ended: the chosen level, then its prior mean + residual
  for (auto& envs : deciding_) envs.clear();
  const int width = action_dim();
  const auto boundary = runtime_.top_boundary();
  for (int e = 0; e < num_envs; ++e) {
    if (!boundary[static_cast<size_t>(e)]) continue;
    if (!deciding[e])
      throw std::logic_error("MixtureInterface: env " + std::to_string(e) +
                             " is at an option boundary but takes no decision");
    const float choice = decisions[static_cast<size_t>(e) * width + choice_column()];
    const int level = static_cast<int>(std::lround(choice)) + 1;
    if (!(choice >= 0.0f) || level < 1 || level > top_ || std::fabs(choice - (level - 1)) > 1e-3f)
      throw std::invalid_argument("MixtureInterface: env " + std::to_string(e) + " chose " +
                                  std::to_string(choice) + "; expected a level index 0 .. " +
                                  std::to_string(top_ - 1) + " in column " +
                                  std::to_string(choice_column()));
    runtime_.set_option_level(e, level);
    deciding_[static_cast<size_t>(level)].push_back(e);
    options_started_[static_cast<size_t>(level)] += 1;
  }
  for (int l = 1; l <= top_; ++l)
    prior_mean_plus_residual(model_.level(l), deciding_[static_cast<size_t>(l)], proprio_,
                             decisions + column_of(l), width, inputs_,
                             runtime_.latents_to_write(l));
  runtime_.step(proprio_.data(), actions_.data());
  rl::write_pd_targets(map_, actions_.data(), num_envs, state);
}

void MixtureInterface::next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) {
  runtime_.begin_episodes(ended);
  const auto boundary = runtime_.top_boundary();
  std::copy(boundary.begin(), boundary.begin() + num_envs, decision_mask);
}

void MixtureInterface::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  runtime_.save(checkpoint, prefix + ".runtime");
}

void MixtureInterface::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  runtime_.load(checkpoint, prefix + ".runtime");
}

}  // namespace mpyr::pyramid
