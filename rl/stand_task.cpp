// StandTask observations, reward, termination and perturbed starts.
#include "rl/stand_task.hpp"

#include <cmath>

#include "engine/random.hpp"

namespace mpyr::rl {

StandTask::StandTask(const engine::Model& model, uint64_t seed, double pose_noise)
    : nq_(model.nq), nv_(model.nv), rest_height_(model.qpos0[2]), seed_(seed), pose_noise_(pose_noise) {}

void StandTask::begin_episodes(const uint8_t* start, const int64_t* episode_index, engine::BatchState<float>& state) {
  for (int e = 0; e < state.num_envs; ++e) {
    if (!start[e]) continue;
    for (int i = 7; i < nq_; ++i) {
      const double noise = pose_noise_ * engine::random_normal(seed_, e, static_cast<uint64_t>(episode_index[e]), i);
      state.q(i, e) = static_cast<float>(noise);
      if (i - 7 < state.nu) state.u(i - 7, e) = 0.0f;
    }
  }
}

void StandTask::observe(const engine::BatchState<float>& state, const int32_t*, const uint8_t* mask,
                        float* observations) {
  const int dim = obs_dim();
  for (int e = 0; e < state.num_envs; ++e) {
    if (mask && !mask[e]) continue;
    float* row = observations + static_cast<size_t>(e) * dim;
    int k = 0;
    row[k++] = state.q(2, e);
    for (int i = 3; i < nq_; ++i) row[k++] = state.q(i, e);
    for (int i = 0; i < nv_; ++i) row[k++] = state.v(i, e);
  }
}

void StandTask::score(const engine::BatchState<float>& state, const int32_t*, float* rewards, uint8_t* terminated,
                      uint8_t*) {
  for (int e = 0; e < state.num_envs; ++e) {
    const double dz = state.q(2, e) - rest_height_;
    rewards[e] = static_cast<float>(std::exp(-40.0 * dz * dz));
    terminated[e] = state.q(2, e) < 0.6f;
  }
}

}  // namespace mpyr::rl
