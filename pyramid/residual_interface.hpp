// Residual Interfaces (paper, "Adaptive Downstream Interfaces"): the task policy refines every
// level of the frozen pyramid at once. Its decision, every control step, is
// [dz_T, ..., dz_1] (T = the top level, 32 each): at a z_T boundary z_T = mu_T(s^p) + dz_T; at each
// boundary of level l < T, z_l = D_(l+1)(z_(l+1), s^p, phase) + dz_l, with dz_l held until its
// next boundary (dz_1 refreshes every step); z_1 -> D_1 -> PD targets. One fused pass per step
// carries the residuals (nn::LevelPass adds them). The decision's columns in effect
// (decision_columns) are dz_1 always and dz_l only at level l's boundaries, so PPO scores each
// residual's likelihood only where it is drawn. Episode starts refresh every level.
#pragma once

#include <string>
#include <vector>

#include "pyramid/pyramid_interface.hpp"

namespace mpyr::pyramid {

class ResidualInterface final : public PyramidInterface {
 public:
  // model: the frozen pyramid (outlives the interface); top: its level the cascade starts at
  // (2 or 3); obs_dim: the env's observation width (s^p in its first columns).
  ResidualInterface(PyramidModel& model, int top, int num_envs, int obs_dim, rl::PdActionMap map);
  int action_dim() const override { return top_ * latent_dim_; }
  void targets(const float* decisions, const uint8_t* deciding, const float* observations,
               int num_envs, engine::BatchState<float>& state) override;
  void next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) override;
  bool decision_columns(const uint8_t* decision_mask, int num_envs,
                        uint8_t* columns) const override;
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const override;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix) override;

  // z_l as used in the last step [num_envs, latent_dim].
  const float* latents(int level) const { return runtime_.latents(level); }
  // First column of dz_level in a decision row.
  int column_of(int level) const { return (top_ - level) * latent_dim_; }

 private:
  // Whether env e's level-l residual refreshes before the next step.
  bool refreshes(int level, int env) const;

  int top_, latent_dim_;
  std::vector<nn::Tensor<float>> held_;  // [level] dz_level held between its boundaries
  std::vector<int> deciding_envs_;
};

}  // namespace mpyr::pyramid
