// `mpyr probe sample`: random rollouts through the frozen pyramid (pyramid/prior_rollouts.hpp):
// latents from a level's prior at every decision boundary, no reference, no termination, seeded
// reference-state starts of the bundled clips. Prints (or --json writes) XY path distance (mean +-
// std), mean speed, action delta, minimum root height and falls (root below 0.15 m).
#include <cstdio>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/level_controller.hpp"
#include "pyramid/prior_rollouts.hpp"

namespace mpyr::apps {
namespace {

int probe_sample(cli::Args& args) {
  const std::string path = args.get_string("pyramid", default_pyramid_path());
  const int level = static_cast<int>(args.get_int("level", 1, 1, 3));
  const int rollouts = static_cast<int>(args.get_int("rollouts", 64, 1, 1 << 16));
  const double seconds = args.get_double("seconds", 10.0, 0.1, 3600.0);
  const bool json = args.flag("json");
  const auto record = args.get_optional("record");
  const int record_envs = static_cast<int>(args.get_int("record-envs", 4, 1, 1 << 16));
  const TeacherOptions options = parse_teacher_options(args, 0);
  args.finish();
  pyramid::PyramidModel model = pyramid::PyramidModel::load(pyramid_checkpoint_path(path));
  if (level > model.num_levels())
    throw cli::UsageError("probe sample: " + path + " has " + std::to_string(model.num_levels()) +
                          " level(s)");
  const engine::Model humanoid = load_model(options.engine);
  std::optional<rl::TrackingRecording> recording;
  if (record) {
    recording.emplace();
    recording->path = *record;
    recording->clips = record_envs;
    recording->label = std::string("z") + std::to_string(level);
    recording->label.append(" prior samples");
  }
  pyramid::LevelController controller(model, level, pyramid::LatentChoice::PriorSample,
                                      options.engine.seed);
  const pyramid::SampleRolloutSummary s = pyramid::sample_rollouts(
      humanoid, load_motions(options.motions, humanoid), tracking_env_config(options, rollouts),
      controller, rollouts, seconds, options.engine.seed, 1.0 / 30.0, recording);
  if (json) {
    std::printf(
        "{\"level\": %d, \"rollouts\": %d, \"seconds\": %.3f, \"path_mean_m\": %.4f, "
        "\"path_std_m\": %.4f, "
        "\"speed_mean_m_s\": %.4f, \"action_delta\": %.5f, \"min_root_height_m\": %.4f, "
        "\"min_root_height_mean_m\": %.4f, \"falls\": %d, \"diverged\": %d, \"fall_height_m\": %.2f}\n",
        level, s.rollouts, seconds, s.path_mean_m, s.path_std_m, s.speed_mean_m_s, s.action_delta,
        s.min_root_height_m, s.min_root_height_mean_m, s.falls, s.diverged, s.fall_height_m);
  } else {
    std::printf("level %d, %d rollouts of %.1f s from the prior (no reference, no termination)\n",
                level, s.rollouts, seconds);
    std::printf("  XY path      %.2f +- %.2f m\n  mean speed   %.3f m/s\n  action delta %.4f\n",
                s.path_mean_m, s.path_std_m, s.speed_mean_m_s, s.action_delta);
    std::printf(
        "  min root     %.3f m (mean of per-rollout minima %.3f m)\n  falls        %d of %d (root "
        "< %.2f m, or diverged)\n  diverged     %d (lanes the engine flagged; figures up to then)\n",
        s.min_root_height_m, s.min_root_height_mean_m, s.falls, s.rollouts, s.fall_height_m, s.diverged);
  }
  return 0;
}

const cli::Registrar registrar(
    {"probe sample",
     "[--pyramid DIR (assets/models/pyramid)] [--level L (1)] [--rollouts N (64)] [--seconds S "
     "(10)] [--json] "
     "[--record FILE.traj [--record-envs K (4)]] "
     "[--motions SET] [--seed K] [--threads T]",
     "random rollouts from a pyramid level's prior: path, speed, action delta, root height, falls",
     probe_sample});

}  // namespace
}  // namespace mpyr::apps
