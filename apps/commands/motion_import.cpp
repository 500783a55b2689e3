// `mpyr motion import <file.bvh|file.npz ...> --out SET`: retargets each file onto the SMPL
// humanoid, pins stance feet, resamples to a common rate and writes one motion-set file.
#include <cstdio>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "rl/progress_bar.hpp"
#include "engine/mjcf_loader.hpp"
#include "humanoid/motion_import.hpp"
#include "humanoid/motion_set_file.hpp"

namespace mpyr::apps {
namespace {

int motion_import_main(cli::Args& args) {
  const std::string out = args.get_string("out", "");
  const auto config_path = args.get_optional("config");
  const double fps = args.get_double("fps", humanoid::kDefaultMotionFps, 1.0, 1000.0);
  const std::string model_path = args.get_string("model", default_model_path());
  const bool no_pin = args.flag("no-pin-feet");
  args.finish(1, 1u << 20);
  if (out.empty()) throw cli::UsageError("motion import: option --out expects the motion-set file to write");

  const engine::Model model = engine::load_mjcf(model_path);
  const humanoid::SmplSkeleton smpl = humanoid::smpl_skeleton_from_model(model);
  humanoid::ImportOptions options;
  options.fps = fps;
  options.pin_feet = !no_pin;
  if (config_path) options.config = humanoid::load_retarget_config(*config_path);
  humanoid::MotionSet set;
  rl::ProgressBar progress("import", static_cast<long>(args.positional().size()));
  for (const std::string& path : args.positional()) {
    set.clips.push_back(humanoid::import_motion_file(path, smpl, options));
    progress.update(static_cast<long>(set.clips.size()));
  }
  progress.finish();
  humanoid::save_motion_set(out, set);
  double seconds = 0.0;
  long frames = 0;
  for (const auto& c : set.clips) {
    seconds += c.duration();
    frames += c.frame_count;
  }
  std::printf("motion_set %s\nclips %zu\nframes %ld\nseconds %.3f\nfps %g\n", out.c_str(), set.clips.size(), frames, seconds, fps);
  return 0;
}

const cli::Registrar registrar({"motion import",
                                "<file.bvh|file.npz ...> --out SET [--config retarget.cfg] [--fps 30] [--model FILE] "
                                "[--no-pin-feet]",
                                "import BVH / AMASS clips onto the SMPL humanoid into a motion-set file", motion_import_main});

}  // namespace
}  // namespace mpyr::apps
