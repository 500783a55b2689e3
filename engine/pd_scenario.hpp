// The stability and benchmark scenario: random PD targets, resampled every few steps, drawn from
// counter-based streams so each environment's targets depend only on (seed, env, step).
#pragma once

#include <cstdint>

#include "engine/batch_state.hpp"

namespace mpyr::engine {

struct PdScenario {
  std::uint64_t seed = 1;
  double target_std = 0.3;  // rad, around the rest pose
  int resample_every = 4;   // physics steps
};

// Writes new targets for every env whose step counter is a multiple of resample_every.
template <class Real>
void update_pd_targets(const Model& model, const PdScenario& scenario, BatchState<Real>& state);

}  // namespace mpyr::engine
