// The raw PD interface.
#include "rl/action_interface.hpp"

#include <algorithm>

namespace mpyr::rl {

void write_pd_targets(const PdActionMap& map, const float* actions, int num_envs,
                      engine::BatchState<float>& state) {
  const int nu = map.size();
  for (int e = 0; e < num_envs; ++e)
    for (int u = 0; u < nu; ++u)
      state.u(u, e) = static_cast<float>(map.target(u, actions[static_cast<size_t>(e) * nu + u]));
}

void RawPdInterface::targets(const float* decisions, const uint8_t* /*deciding*/,
                             const float* /*observations*/, int num_envs,
                             engine::BatchState<float>& state) {
  write_pd_targets(map_, decisions, num_envs, state);
}

void RawPdInterface::next_decisions(const uint8_t* /*ended*/, int num_envs,
                                    uint8_t* decision_mask) {
  std::fill(decision_mask, decision_mask + num_envs, 1);
}

}  // namespace mpyr::rl
