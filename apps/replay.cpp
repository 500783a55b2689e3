// The stability scenario replayed to its final state hash.
#include "apps/replay.hpp"

#include <algorithm>

#include "engine/pd_scenario.hpp"
#include "engine/trajectory.hpp"

namespace mpyr::apps {
namespace {

template <class Real>
ReplayResult replay(const EngineOptions& options, const ReplayOptions& replay) {
  engine::Simulator<Real> sim(load_model(options), options.config);
  auto state = sim.make_state(replay.envs);
  engine::PdScenario scenario;
  scenario.seed = options.seed;
  engine::TrajectoryRecorder recorder(sim.model(), std::min(replay.record_envs, replay.envs),
                                      options.config.timestep);
  for (long s = 0; s < replay.steps; ++s) {
    engine::update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
    if (replay.record) recorder.capture(state);
  }
  if (replay.record) recorder.write(*replay.record);
  return {engine::batch_state_hash(state), state.flagged_count()};
}

}  // namespace

ReplayResult run_replay(const EngineOptions& options, const ReplayOptions& replay_options) {
  return options.precision == "double" ? replay<double>(options, replay_options)
                                       : replay<float>(options, replay_options);
}

}  // namespace mpyr::apps
