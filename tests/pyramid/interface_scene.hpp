// The scene of the downstream interface tests: the bundled humanoid with a speed task and a
// seeded three-level pyramid (small networks, normalisers from real start observations), and envs
// through each interface over it. One thread, so the tests compare bit patterns.
#pragma once

#include <omp.h>

#include <memory>
#include <vector>

#include "../rl/bundled_assets.hpp"
#include "pyramid/latent_interface.hpp"
#include "pyramid/mixture_interface.hpp"
#include "pyramid/residual_interface.hpp"
#include "rl/speed_task.hpp"

namespace mpyr::pyramid {
namespace {

const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

constexpr int kEnvs = 12;

LevelSpec spec_of(int level) {
  LevelSpec spec;  // level 1: 358-d s^p, 576-d goal, 69 actions
  spec.level = level;
  if (level > 1) {
    spec.horizon = level == 2 ? 5 : 10;
    spec.phases = level == 2 ? 5 : 2;
    spec.output_dim = 32;
  }
  return spec;
}

struct Scene {
  engine::Model model = rl::testing_assets::bundled_humanoid();
  PyramidModel pyramid;
  std::shared_ptr<rl::SpeedTask> task;

  Scene() {
    task = std::make_shared<rl::SpeedTask>(model, engine::StepConfig{},
                                           rl::testing_assets::bundled_motions(model),
                                           rl::DownstreamTaskConfig{});
    // statistics from the start observations of a raw env, so the normalisers are not trivial
    rl::HumanoidEnvConfig config;
    config.num_envs = kEnvs;
    rl::HumanoidEnv raw(model, config, task);
    const rl::VecEnvStep start = raw.reset(1);
    std::vector<float> rows(static_cast<size_t>(kEnvs) * (358 + 576));
    for (int e = 0; e < kEnvs; ++e)
      for (int j = 0; j < 358 + 576; ++j)
        rows[static_cast<size_t>(e) * (358 + 576) + j] =
            j < 358 ? start.observations[static_cast<size_t>(e) * raw.obs_dim() + j]
                    : 0.1f * (j % 7);
    for (int l = 1; l <= 3; ++l) {
      LatentLevel level(spec_of(l), LevelSizes{{32}, {32}, {48}});
      level.init(static_cast<uint64_t>(10 + l));
      level.update_statistics(rows.data(), kEnvs);
      pyramid.add_level(std::move(level));
    }
  }

  std::unique_ptr<rl::HumanoidEnv> residual_env(std::shared_ptr<ResidualInterface>* out = nullptr) {
    rl::HumanoidEnvConfig config;
    config.num_envs = kEnvs;
    auto interface = std::make_shared<ResidualInterface>(pyramid, 3, kEnvs, task->obs_dim(),
                                                         rl::PdActionMap::from_model(model));
    if (out) *out = interface;
    return std::make_unique<rl::HumanoidEnv>(model, config, task, interface);
  }

  std::unique_ptr<rl::HumanoidEnv> mixture_env(std::shared_ptr<MixtureInterface>* out = nullptr) {
    rl::HumanoidEnvConfig config;
    config.num_envs = kEnvs;
    auto interface = std::make_shared<MixtureInterface>(pyramid, kEnvs, task->obs_dim(),
                                                        rl::PdActionMap::from_model(model));
    if (out) *out = interface;
    return std::make_unique<rl::HumanoidEnv>(model, config, task, interface);
  }

  std::unique_ptr<rl::HumanoidEnv> env(int level, std::shared_ptr<LatentInterface>* out = nullptr) {
    rl::HumanoidEnvConfig config;
    config.num_envs = kEnvs;
    auto interface = std::make_shared<LatentInterface>(pyramid, level, kEnvs, task->obs_dim(),
                                                       rl::PdActionMap::from_model(model));
    if (out) *out = interface;
    return std::make_unique<rl::HumanoidEnv>(model, config, task, interface);
  }
};

}  // namespace
}  // namespace mpyr::pyramid
