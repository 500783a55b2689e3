// ResidualInterface: the top latent from the prior mean plus its residual, the lower residuals
// held between their boundaries, one fused pass per step.
#include "pyramid/residual_interface.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace mpyr::pyramid {

ResidualInterface::ResidualInterface(PyramidModel& model, int top, int num_envs, int obs_dim,
                                     rl::PdActionMap map)
    : PyramidInterface("ResidualInterface", model, top, num_envs, obs_dim, std::move(map)),
      top_(top),
      latent_dim_(model.level(1).spec().latent_dim) {
  if (top < 2)
    throw std::invalid_argument("ResidualInterface: a cascade needs a top level of 2 or 3, got " +
                                std::to_string(top));
  for (int l = 2; l <= top; ++l)
    if (model.level(l).spec().latent_dim != latent_dim_)
      throw std::invalid_argument("ResidualInterface: the levels' latents differ in width");
  held_.resize(static_cast<size_t>(top_ + 1));
  for (int l = 1; l < top_; ++l) {
    held_[static_cast<size_t>(l)] = nn::Tensor<float>(num_envs, latent_dim_);
    held_[static_cast<size_t>(l)].fill(0.0f);
    runtime_.set_residual(l, held_[static_cast<size_t>(l)].data());
  }
}

bool ResidualInterface::refreshes(int level, int env) const {
  const int horizon = model_.level(level).spec().horizon;
  return runtime_.block_step(env) % horizon == 0;
}

void ResidualInterface::targets(const float* decisions, const uint8_t* deciding,
                                const float* observations, int num_envs,
                                engine::BatchState<float>& state) {
  gather_proprio(observations, num_envs);
  const int width = action_dim();
  for (int e = 0; e < num_envs; ++e)
    if (!deciding[e])
      throw std::logic_error("ResidualInterface: env " + std::to_string(e) +
                             " takes no decision (the cascade decides every step)");
  // the lower residuals: dz_l refreshed at level l's boundaries, held otherwise
  for (int l = 1; l < top_; ++l)
    for (int e = 0; e < num_envs; ++e)
      if (refreshes(l, e))
        std::memcpy(held_[static_cast<size_t>(l)].row(e),
                    decisions + static_cast<size_t>(e) * width + column_of(l),
                    sizeof(float) * latent_dim_);
  // the top latent: prior mean + dz_T at the top boundaries
  deciding_envs_.clear();
  const auto boundary = runtime_.top_boundary();
  for (int e = 0; e < num_envs; ++e)
    if (boundary[static_cast<size_t>(e)]) deciding_envs_.push_back(e);
  prior_mean_plus_residual(model_.level(top_), deciding_envs_, proprio_,
                           decisions + column_of(top_), width, inputs_, runtime_.top_latents());
  decode_into(state);
}

void ResidualInterface::next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) {
  runtime_.begin_episodes(ended);
  std::fill(decision_mask, decision_mask + num_envs, 1);
}

bool ResidualInterface::decision_columns(const uint8_t*, int num_envs, uint8_t* columns) const {
  const int width = action_dim();
  for (int e = 0; e < num_envs; ++e)
    for (int l = 1; l <= top_; ++l)
      std::fill_n(columns + static_cast<size_t>(e) * width + column_of(l), latent_dim_,
                  static_cast<uint8_t>(refreshes(l, e)));
  return true;
}

void ResidualInterface::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  PyramidInterface::save(checkpoint, prefix);
  for (int l = 1; l < top_; ++l) {
    const nn::Tensor<float>& held = held_[static_cast<size_t>(l)];
    checkpoint.put(prefix + ".dz" + std::to_string(l), {held.rows(), held.cols()},
                   std::span<const float>(held.data(), static_cast<size_t>(held.size())));
  }
}

void ResidualInterface::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  PyramidInterface::load(checkpoint, prefix);
  for (int l = 1; l < top_; ++l) {
    nn::Tensor<float>& held = held_[static_cast<size_t>(l)];
    checkpoint.get(prefix + ".dz" + std::to_string(l), {held.rows(), held.cols()},
                   std::span<float>(held.data(), static_cast<size_t>(held.size())));
  }
}

}  // namespace mpyr::pyramid
