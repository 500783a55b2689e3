// Shared setup of the tracking teacher commands.
#include "apps/teacher_setup.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "humanoid/clip_selection.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::apps {

std::string default_motion_set_path() {
  namespace fs = std::filesystem;
  const fs::path model = default_model_path();  // <root>/assets/smpl_humanoid.xml
  return (model.parent_path().parent_path() / "data" / "motions" / "cmu.motionset").string();
}

void add_teacher_options(CLI::App& app, TeacherOptions& o, int default_envs) {
  o.motions = default_motion_set_path();
  o.envs = default_envs;
  o.engine.config.gain_scale = kTrackingGainScale;
  cli::add_string(app, "motions", o.motions, "the motion set", "SET");
  cli::default_text(cli::add_string(app, "held-out", o.held_out,
                                    "the held-out clips (a clip list file), or none", "FILE|none"),
                    "the motion set's sibling .heldout when there is one");
  CLI::Option* envs = cli::add_int(app, "envs", o.envs, 1, 1 << 20, "envs stepped at once");
  if (default_envs <= 0) cli::default_text(envs, "none: this command sizes its own envs");
  cli::add_int(app, "episode-steps", o.max_episode_steps, 1, 1 << 24,
               "the longest episode, in control steps");
  add_engine_options(app, o.engine);
}

void finish_teacher_options(TeacherOptions& o) {
  if (o.held_out == "none") {
    o.held_out.clear();
  } else if (o.held_out.empty()) {
    std::filesystem::path split(o.motions);
    if (split.extension() == ".motionset") split.replace_extension(".heldout");
    if (split != std::filesystem::path(o.motions) && std::filesystem::exists(split))
      o.held_out = split.string();
  }
  // The humanoid environment (tracking, tasks, the pyramid's rollouts) steps the float engine.
  if (o.engine.precision != "float")
    throw cli::UsageError("option --precision " + o.engine.precision +
                          ": the humanoid environment runs the float engine (double is for sim, "
                          "replay-hash and bench physics)");
  finish_engine_options(o.engine);
}

std::shared_ptr<const humanoid::MotionLibrary> load_motions(const std::string& path, const engine::Model& model) {
  return std::make_shared<const humanoid::MotionLibrary>(humanoid::load_motion_set(path), model);
}

std::vector<int> held_out_clips(const TeacherOptions& options, const humanoid::MotionLibrary& library) {
  if (options.held_out.empty()) return {};
  return humanoid::read_clip_list(options.held_out, library);
}

rl::HumanoidEnvConfig tracking_env_config(const TeacherOptions& options, int envs) {
  rl::HumanoidEnvConfig config;
  config.num_envs = envs;
  config.max_episode_steps = options.max_episode_steps;
  config.physics = options.engine.config;
  // Control stays at 30 Hz (what every policy and pyramid level was trained at) whatever --dt:
  // a finer step takes more physics steps per control step.
  const double control_period = rl::HumanoidEnvConfig{}.control_dt();  // the defaults': 4 x 1/120 s
  const double per_control = control_period / config.physics.timestep;
  const long substeps = std::lround(per_control);
  if (substeps < 1 || std::fabs(per_control - static_cast<double>(substeps)) > 1e-6 * per_control) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "--dt %g: the 1/30 s control step is %g such steps; give a whole fraction of it (1/120, "
                  "1/240, 1/480 ...)",
                  config.physics.timestep, per_control);
    throw cli::UsageError(text);
  }
  config.substeps = static_cast<int>(substeps);
  return config;
}

}  // namespace mpyr::apps
