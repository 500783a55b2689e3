// `mpyr motion import <file.bvh|file.npz|DIR ...> --out SET [--recursive]`: retargets each file
// onto the SMPL humanoid, pins stance feet, resamples to a common rate and writes one motion-set
// file. Files import in parallel; one that fails is skipped and listed (also in SET.skipped.tsv).
#include "humanoid/motion_import.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "engine/mjcf_loader.hpp"
#include "humanoid/motion_folder_import.hpp"
#include "humanoid/motion_set_file.hpp"
#include "rl/progress_bar.hpp"

namespace mpyr::apps {
namespace {

// Files as given; directories (only with --recursive) as their sorted .npz / .bvh files.
std::vector<humanoid::MotionInput> collect_inputs(const std::vector<std::string>& positional,
                                                  bool recursive) {
  std::vector<humanoid::MotionInput> inputs;
  for (const std::string& path : positional) {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) {
      inputs.push_back(humanoid::motion_file_input(path));
      continue;
    }
    if (!recursive)
      throw cli::UsageError(
          "motion import: '" + path +
          "' is a directory; add --recursive to import the .npz and .bvh files under it");
    const std::vector<humanoid::MotionInput> found = humanoid::find_motion_files(path);
    if (found.empty())
      std::fprintf(stderr, "motion import: no .npz or .bvh files under %s\n", path.c_str());
    inputs.insert(inputs.end(), found.begin(), found.end());
  }
  if (inputs.empty()) throw std::runtime_error("no .npz or .bvh files to import");
  return inputs;
}

// The list on stderr and, when there is one, in `tsv_path` (a stale list from an earlier run is
// removed).
void report_skipped(const std::vector<humanoid::SkippedFile>& skipped, std::size_t files,
                    const std::string& tsv_path) {
  std::error_code ec;
  if (skipped.empty()) {
    std::filesystem::remove(tsv_path, ec);
    return;
  }
  std::fprintf(stderr, "motion import: skipped %zu of %zu files (listed in %s):\n", skipped.size(),
               files, tsv_path.c_str());
  for (const humanoid::SkippedFile& file : skipped) {
    // Motion-file errors start with the path already.
    if (file.reason.rfind(file.path + ":", 0) == 0)
      std::fprintf(stderr, "  %s\n", file.reason.c_str());
    else
      std::fprintf(stderr, "  %s: %s\n", file.path.c_str(), file.reason.c_str());
  }
  std::ofstream tsv(tsv_path, std::ios::binary | std::ios::trunc);
  tsv << humanoid::skipped_files_tsv(skipped);
  if (!tsv.flush()) throw std::runtime_error("cannot write the skipped-file list " + tsv_path);
}

int motion_import_main(cli::Args& args) {
  const std::string out = args.get_string("out", "");
  const auto config_path = args.get_optional("config");
  const double fps = args.get_double("fps", humanoid::kDefaultMotionFps, 1.0, 1000.0);
  const std::string model_path = args.get_string("model", default_model_path());
  const bool no_pin = args.flag("no-pin-feet");
  const bool recursive = args.flag("recursive");
  const int threads = static_cast<int>(args.get_int("threads", omp_get_num_procs(), 1, 1024));
  args.finish(1, 1u << 20);
  if (out.empty())
    throw cli::UsageError("motion import: option --out expects the motion-set file to write");
  const std::vector<humanoid::MotionInput> inputs = collect_inputs(args.positional(), recursive);

  const engine::Model model = engine::load_mjcf(model_path);
  const humanoid::SmplSkeleton smpl = humanoid::smpl_skeleton_from_model(model);
  humanoid::ImportOptions options;
  options.fps = fps;
  options.pin_feet = !no_pin;
  if (config_path) options.config = humanoid::load_retarget_config(*config_path);
  rl::ProgressBar progress("import", static_cast<long>(inputs.size()));
  const humanoid::MotionImportResult result = humanoid::import_motion_files(
      inputs, smpl, options, threads, [&](long done) { progress.update(done); });
  progress.finish();
  if (result.ignored_body_shape)
    std::fprintf(
        stderr,
        "motion import: note: betas and gender ignored: clips are retargeted onto the bundled SMPL "
        "humanoid's body\n");
  report_skipped(result.skipped, inputs.size(), out + ".skipped.tsv");
  const humanoid::MotionSet& set = result.set;
  if (set.clips.empty())
    throw std::runtime_error("no clip imported: all " + std::to_string(inputs.size()) +
                             " files were skipped");
  humanoid::save_motion_set(out, set);
  double seconds = 0.0;
  long frames = 0;
  for (const auto& c : set.clips) {
    seconds += c.duration();
    frames += c.frame_count;
  }
  std::printf("motion_set %s\nclips %zu\nskipped %zu\nframes %ld\nseconds %.3f\nfps %g\n",
              out.c_str(), set.clips.size(), result.skipped.size(), frames, seconds, fps);
  return 0;
}

const cli::Registrar registrar(
    {"motion import",
     "<file.bvh|file.npz|DIR ...> --out SET [--recursive] [--threads T] [--config retarget.cfg] "
     "[--fps 30] "
     "[--model FILE] [--no-pin-feet]",
     "import BVH / AMASS clips (or folders of them) onto the SMPL humanoid into a motion-set file",
     motion_import_main});

}  // namespace
}  // namespace mpyr::apps
