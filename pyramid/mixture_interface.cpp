// MixtureInterface: the chosen level's prior mean plus its residual at each option boundary, the
// fused unfolding of every env's option each control step, the teacher's PD mapping.
#include "pyramid/mixture_interface.hpp"

#include <cmath>
#include <stdexcept>

namespace mpyr::pyramid {

MixtureInterface::MixtureInterface(PyramidModel& model, int num_envs, int obs_dim,
                                   rl::PdActionMap map)
    : PyramidInterface("MixtureInterface", model, model.num_levels(), num_envs, obs_dim,
                       std::move(map)),
      top_(model.num_levels()),
      latent_dim_(model.level(1).spec().latent_dim) {
  if (top_ < 2)
    throw std::invalid_argument(
        "MixtureInterface: a choice of interfaces needs a pyramid of 2 or "
        "more levels, this one has " +
        std::to_string(top_));
  for (int l = 2; l <= top_; ++l)
    if (model.level(l).spec().latent_dim != latent_dim_)
      throw std::invalid_argument("MixtureInterface: the levels' latents differ in width (z1 " +
                                  std::to_string(latent_dim_) + ", z" + std::to_string(l) + " " +
                                  std::to_string(model.level(l).spec().latent_dim) + ")");
  deciding_.resize(static_cast<size_t>(top_ + 1));
  options_started_.assign(static_cast<size_t>(top_ + 1), 0);
}

void MixtureInterface::targets(const float* decisions, const uint8_t* deciding,
                               const float* observations, int num_envs,
                               engine::BatchState<float>& state) {
  gather_proprio(observations, num_envs);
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
  decode_into(state);
}

}  // namespace mpyr::pyramid
