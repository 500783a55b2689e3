// LatentInterface: prior mean + residual at the level's boundaries, the fused unfolding every
// control step, the teacher's PD mapping.
#include "pyramid/latent_interface.hpp"

#include <stdexcept>

namespace mpyr::pyramid {

LatentInterface::LatentInterface(PyramidModel& model, int level, int num_envs, int obs_dim,
                                 rl::PdActionMap map)
    : PyramidInterface("LatentInterface", model, level, num_envs, obs_dim, std::move(map)),
      level_(level),
      latent_dim_(model.level(level).spec().latent_dim) {}

void LatentInterface::targets(const float* decisions, const uint8_t* deciding,
                              const float* observations, int num_envs,
                              engine::BatchState<float>& state) {
  gather_proprio(observations, num_envs);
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
  decode_into(state);
}

}  // namespace mpyr::pyramid
