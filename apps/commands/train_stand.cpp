// `mpyr train stand`: PPO on the humanoid's simplest task (stay upright from a perturbed rest
// pose) through the same run directory, logging and resume machinery as the tracking teacher.
#include <cstdio>
#include <memory>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "apps/training_run.hpp"
#include "rl/stand_task.hpp"

namespace mpyr::apps {
namespace {

int train_stand(cli::Args& args) {
  TrainingRunOptions run = parse_run_options(args, "train stand", 50);
  const int envs = static_cast<int>(args.get_int("envs", 256, 1, 1 << 20));
  const auto config_file = args.get_optional("config");
  run.record_path = args.get_string("record", "");
  run.record_envs = static_cast<int>(args.get_int("record-envs", 4, 1, 64));
  const EngineOptions engine = parse_engine_options(args);
  args.finish();
  if (run.directory.empty()) throw cli::UsageError("train stand: give --out DIR (new run) or --resume DIR");

  rl::PpoConfig config;
  config.actor_hidden = {256, 256};
  config.critic_hidden = {256, 256};
  config.minibatch_size = 2048;
  config.seed = engine.seed;
  if (config_file) config = rl::load_ppo_config(*config_file, config);
  run.command_line = args.command_line();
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

const cli::Registrar registrar({"train stand",
                                "--out DIR | --resume DIR [--iterations N] [--envs N] [--config FILE.toml] "
                                "[--checkpoint-every K] [--record FILE [--record-envs E]] [--threads T] [--seed K]",
                                "PPO on the stand-upright task (exercises the training machinery)", train_stand});

}  // namespace
}  // namespace mpyr::apps
