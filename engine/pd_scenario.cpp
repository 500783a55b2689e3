// Random PD targets for the stability scenario, clamped to the joint ranges.
#include "engine/pd_scenario.hpp"

#include <algorithm>

#include "engine/random.hpp"

namespace mpyr::engine {

template <class Real>
void update_pd_targets(const Model& model, const PdScenario& scenario, BatchState<Real>& state) {
  // Each env's draws depend on (seed, env, draw, actuator) alone, so envs can be split over threads.
#pragma omp parallel for schedule(static) if (state.num_envs >= 64)
  for (int e = 0; e < state.num_envs; ++e) {
    const std::uint64_t step = state.steps[e];
    if (step % scenario.resample_every != 0) continue;
    const std::uint64_t draw = step / scenario.resample_every;
    for (int a = 0; a < model.nu(); ++a) {
      const int j = model.actuator_joint[a];
      const double rest = model.qpos0[model.joint_qpos_adr[j]];
      double target = rest + scenario.target_std * random_normal(scenario.seed, e, draw, a);
      if (model.joint_limited[j]) target = std::clamp(target, model.joint_range[j][0], model.joint_range[j][1]);
      state.u(a, e) = static_cast<Real>(target);
    }
  }
}

template void update_pd_targets<float>(const Model&, const PdScenario&, BatchState<float>&);
template void update_pd_targets<double>(const Model&, const PdScenario&, BatchState<double>&);

}  // namespace mpyr::engine
