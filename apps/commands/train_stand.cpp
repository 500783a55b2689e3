// `mpyr train stand`: PPO on the humanoid's simplest task (stay upright from a perturbed rest
// pose) through the same run directory, logging and resume machinery as the tracking teacher.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "apps/training_run.hpp"
#include "rl/stand_task.hpp"

namespace mpyr::apps {
namespace {

struct StandOptions {
  TrainingRunOptions run;
  int envs = 256;
  std::optional<std::string> config;
  EngineOptions engine;
};

int train_stand(StandOptions& o, const cli::Invocation& call) {
  TrainingRunOptions& run = o.run;
  const int envs = o.envs;
  const auto& config_file = o.config;
  const EngineOptions& engine = o.engine;
  finish_engine_options(engine);
  if (run.directory.empty()) throw cli::UsageError("train stand: give --out DIR (new run) or --resume DIR");

  rl::PpoConfig config;
  config.actor_hidden = {256, 256};
  config.critic_hidden = {256, 256};
  config.minibatch_size = 2048;
  config.seed = engine.seed;
  if (config_file) config = rl::load_ppo_config(*config_file, config);
  run.command_line = call.command_line();
  config = prepare_run_directory(run, config);

  const engine::Model model = load_model(engine);
  rl::HumanoidEnvConfig env_config;
  env_config.num_envs = envs;
  env_config.physics = engine.config;
  rl::HumanoidEnv env(model, env_config, std::make_shared<rl::StandTask>(model, config.seed));
  rl::Ppo ppo(env.obs_dim(), env.action_dim(), envs, config);
  run_training(env, ppo, run);
  std::printf("run %s: %lld iterations, log %s/log.jsonl, checkpoint %s/checkpoint.ckpt\n", run.directory.c_str(),
              static_cast<long long>(ppo.iterations()), run.directory.c_str(), run.directory.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<StandOptions>();
  add_run_options(app, o->run, "train stand", 50);
  cli::add_int(app, "envs", o->envs, 1, 1 << 20, "envs stepped at once");
  cli::add_optional(app, "config", o->config, "PPO settings (TOML, docs/configs.md)", "FILE.toml");
  cli::add_string(app, "record", o->run.record_path,
                  "record the first envs of the last iteration's rollout (a trajectory)",
                  "FILE.traj");
  cli::add_int(app, "record-envs", o->run.record_envs, 1, 64, "envs recorded");
  add_engine_options(app, o->engine);
  return [o](const cli::Invocation& call) { return train_stand(*o, call); };
}

const cli::Registrar registrar({"train stand",
                                "PPO on the stand-upright task (exercises the training machinery)",
                                setup});

}  // namespace
}  // namespace mpyr::apps
