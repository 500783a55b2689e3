// What `train teacher` and `eval tracking` share: the motion set and humanoid they load, the
// tracking environment settings (PD gain scale, episode cap) and how a run's config is found.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "humanoid/motion_library.hpp"
#include "humanoid/tracking_gains.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::apps {

// The bundled CMU motion set (data/motions/cmu.motionset), found like the bundled humanoid.
std::string default_motion_set_path();

// PD gains for tracking: humanoid::kTrackingGainScale (why: humanoid/tracking_gains.hpp),
// overridable with --gain-scale.
inline constexpr double kTrackingGainScale = humanoid::kTrackingGainScale;

struct TeacherOptions {
  EngineOptions engine;
  std::string motions;
  // Held-out split: a clip list file (humanoid/clip_selection.hpp); empty: none. By default the
  // motion set's sibling <set without .motionset>.heldout when there is one (data/motions/cmu.heldout).
  std::string held_out;
  int envs = 1024;
  int max_episode_steps = 300;
};

// Declares --motions, --held-out FILE|none, --envs (default_envs; 0 for a command that sizes its
// own envs and ignores it), --episode-steps and the engine options (gain scale defaulting to
// kTrackingGainScale) on `app`, bound to `options`.
void add_teacher_options(CLI::App& app, TeacherOptions& options, int default_envs);
// After the parse: the held-out split (none, the file given, or by default the motion set's
// sibling .heldout when there is one) and the thread count.
void finish_teacher_options(TeacherOptions& options);

std::shared_ptr<const humanoid::MotionLibrary> load_motions(const std::string& path, const engine::Model& model);
// The held-out clips of options.held_out in `library` (none without a split).
std::vector<int> held_out_clips(const TeacherOptions& options, const humanoid::MotionLibrary& library);
rl::HumanoidEnvConfig tracking_env_config(const TeacherOptions& options, int envs);

}  // namespace mpyr::apps
