// The fixed latent interfaces of the downstream tasks (paper, "Downstream Control with Fixed
// Interfaces"): the task policy acts in level l's latent space as a residual around the frozen
// prior's mean, z_l = mu_l(s^p) + dz, one decision every H_l = 1, 5, 10 control steps, unfolded
// through the frozen decoders D_l .. D_1 by the fused runtime into the teacher's action space and
// from there to PD targets (the teacher's mapping). The policy's decision row is dz (latent_dim
// numbers); its likelihood is over dz only. The observations' first proprio_dim columns must be
// s^p (rl::DownstreamTask's layout). Block state and held latents go into the env checkpoint.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pyramid/pyramid_interface.hpp"

namespace mpyr::pyramid {

class LatentInterface final : public PyramidInterface {
 public:
  // model: the frozen pyramid (outlives the interface); obs_dim: the env's observation width.
  LatentInterface(PyramidModel& model, int level, int num_envs, int obs_dim, rl::PdActionMap map);
  int action_dim() const override { return latent_dim_; }
  int level() const { return level_; }
  int horizon() const { return runtime_.top_horizon(); }
  void targets(const float* decisions, const uint8_t* deciding, const float* observations,
               int num_envs, engine::BatchState<float>& state) override;

  // z_l of the envs' running decisions (prior mean + residual) [num_envs, latent_dim].
  const float* latents() const { return runtime_.latents(level_); }
  // z_l (l = 1 .. level) as used in the last step [num_envs, latent_dim(l)].
  const float* decoded_latents(int level) const { return runtime_.latents(level); }

 private:
  int level_, latent_dim_;
  std::vector<int> deciding_envs_;
};

}  // namespace mpyr::pyramid
