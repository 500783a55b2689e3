// Shared setup of the tracking teacher commands.
#include "apps/teacher_setup.hpp"

#include <filesystem>

#include "humanoid/clip_selection.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::apps {

std::string default_motion_set_path() {
  namespace fs = std::filesystem;
  const fs::path model = default_model_path();  // <root>/assets/smpl_humanoid.xml
  return (model.parent_path().parent_path() / "data" / "motions" / "cmu.motionset").string();
}

TeacherOptions parse_teacher_options(cli::Args& args, int default_envs) {
  TeacherOptions o;
  o.motions = args.get_string("motions", default_motion_set_path());
  const std::string held_out = args.get_string("held-out", "");
  if (held_out == "none") {
    o.held_out.clear();
  } else if (!held_out.empty()) {
    o.held_out = held_out;
  } else {
    std::filesystem::path split(o.motions);
    if (split.extension() == ".motionset") split.replace_extension(".heldout");
    if (split != std::filesystem::path(o.motions) && std::filesystem::exists(split)) o.held_out = split.string();
  }
  o.envs = static_cast<int>(args.get_int("envs", default_envs, 1, 1 << 20));
  o.max_episode_steps = static_cast<int>(args.get_int("episode-steps", 300, 1, 1 << 24));
  const bool gain_given = args.get_optional("gain-scale").has_value();
  o.engine = parse_engine_options(args);
  if (!gain_given) o.engine.config.gain_scale = kTrackingGainScale;
  return o;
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
  return config;
}

}  // namespace mpyr::apps
