// Mixture of Interfaces (paper, "Adaptive Downstream Interfaces" and its appendix): at each of its
// decision boundaries an env's policy picks a level g in {1 .. T} of the frozen pyramid and a
// residual for it; z_g = mu_g(s^p) + dz_g is unfolded by D_g .. D_1 for H_g control steps (1, 5,
// 10), then the env decides again (and at every episode start). The decision row is [dz_1 | dz_2 |
// .. | dz_T | g - 1]: one block of latent_dim per level, of which only the chosen one takes effect,
// and the choice as a number (rl::GaussianPolicy with a selector writes rows of this shape; PPO
// scores log p(g) + log N(dz_g)). All envs decode in one fused pass per step whatever their levels
// (PyramidRuntime's option levels). Block state, option levels and held latents go into the env
// checkpoint.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pyramid/pyramid_interface.hpp"

namespace mpyr::pyramid {

class MixtureInterface final : public PyramidInterface {
 public:
  // model: the frozen pyramid (outlives the interface), every level of it selectable; obs_dim:
  // the env's observation width (s^p in its first columns).
  MixtureInterface(PyramidModel& model, int num_envs, int obs_dim, rl::PdActionMap map);
  int levels() const { return top_; }
  int latent_dim() const { return latent_dim_; }
  int action_dim() const override { return top_ * latent_dim_ + 1; }
  // The column holding the choice, and the first column of level l's residual.
  int choice_column() const { return top_ * latent_dim_; }
  int column_of(int level) const { return (level - 1) * latent_dim_; }
  void targets(const float* decisions, const uint8_t* deciding, const float* observations,
               int num_envs, engine::BatchState<float>& state) override;

  // The level env e's running option decodes from.
  int option_level(int env) const { return runtime_.option_level(env); }
  // z_l as used in the last step [num_envs, latent_dim] (for the envs whose option covers l).
  const float* latents(int level) const { return runtime_.latents(level); }
  // Options started so far per level [levels + 1] (index 0 unused), since construction.
  const std::vector<int64_t>& options_started() const { return options_started_; }

 private:
  int top_, latent_dim_;
  std::vector<std::vector<int>> deciding_;  // [level] envs starting an option at it this step
  std::vector<int64_t> options_started_;
};

}  // namespace mpyr::pyramid
