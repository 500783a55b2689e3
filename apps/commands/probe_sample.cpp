// `mpyr probe sample`: random rollouts through the frozen pyramid (pyramid/prior_rollouts.hpp):
// latents from a level's prior at every decision boundary, no reference, no termination, seeded
// reference-state starts of the bundled clips. Prints (or --json writes) XY path distance (mean +-
// std), mean speed, action delta, minimum root height and falls (root below 0.15 m).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/level_controller.hpp"
#include "pyramid/prior_rollouts.hpp"

namespace mpyr::apps {
namespace {

struct SampleOptions {
  std::string pyramid = default_pyramid_path();
  int level = 1, rollouts = 64, record_envs = 4;
  double seconds = 10.0;
  bool json = false;
  std::optional<std::string> record;
  TeacherOptions teacher;
};

int probe_sample(SampleOptions& o) {
  const std::string& path = o.pyramid;
  const int level = o.level;
  const int rollouts = o.rollouts;
  const double seconds = o.seconds;
  const bool json = o.json;
  const auto& record = o.record;
  const int record_envs = o.record_envs;
  TeacherOptions& options = o.teacher;
  finish_teacher_options(options);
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

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<SampleOptions>();
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid (an export or a run)", "DIR|FILE");
  cli::add_int(app, "level", o->level, 1, 3, "the level whose prior is sampled");
  cli::add_int(app, "rollouts", o->rollouts, 1, 1 << 16, "rollouts, one env each");
  cli::add_number(app, "seconds", o->seconds, 0.1, 3600.0, "length of each rollout");
  cli::add_flag(app, "json", o->json, "print the statistics as one JSON object");
  cli::add_optional(app, "record", o->record, "record the first rollouts (a trajectory)",
                    "FILE.traj");
  cli::add_int(app, "record-envs", o->record_envs, 1, 1 << 16, "rollouts recorded");
  add_teacher_options(app, o->teacher, 0);
  return [o](const cli::Invocation&) { return probe_sample(*o); };
}

const cli::Registrar registrar(
    {"probe sample",
     "random rollouts from a pyramid level's prior: path, speed, action delta, root height, falls",
     setup});

}  // namespace
}  // namespace mpyr::apps
