// `mpyr motion import <file.bvh|file.npz|DIR ...> --out SET [--recursive]`: retargets each file
// onto the SMPL humanoid, pins stance feet, resamples to a common rate and writes one motion-set
// file. Files import in parallel; one that fails is skipped and listed (also in SET.skipped.tsv).
#include "humanoid/motion_import.hpp"

#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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

struct ImportOptions {
  std::vector<std::string> inputs;
  std::string out;
  std::optional<std::string> config;
  double fps = humanoid::kDefaultMotionFps;
  std::string model = default_model_path();
  bool no_pin = false, recursive = false;
  int threads = omp_get_num_procs();
};

int motion_import_main(const ImportOptions& o) {
  const std::string& out = o.out;
  const auto& config_path = o.config;
  const double fps = o.fps;
  const std::string& model_path = o.model;
  const bool no_pin = o.no_pin;
  const int threads = o.threads;
  if (out.empty())
    throw cli::UsageError("motion import: option --out expects the motion-set file to write");
  const std::vector<humanoid::MotionInput> inputs = collect_inputs(o.inputs, o.recursive);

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

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<ImportOptions>();
  cli::add_positionals(app, "INPUT", o->inputs, 1, 1u << 20,
                       "BVH and AMASS .npz files, and folders of them with --recursive");
  cli::add_string(app, "out", o->out, "the motion-set file written", "SET");
  cli::add_flag(app, "recursive", o->recursive,
                "import the .npz and .bvh files under folders given");
  cli::add_int(app, "threads", o->threads, 1, 1024, "files imported at once");
  cli::add_optional(app, "config", o->config, "the retargeting settings", "FILE");
  cli::add_number(app, "fps", o->fps, 1.0, 1000.0, "the frame rate clips are resampled to");
  cli::add_string(app, "model", o->model, "the humanoid retargeted onto (MJCF)", "FILE");
  cli::add_flag(app, "no-pin-feet", o->no_pin, "leave stance feet where retargeting puts them");
  return [o](const cli::Invocation&) { return motion_import_main(*o); };
}

const cli::Registrar registrar(
    {"motion import",
     "import BVH / AMASS clips (or folders of them) onto the SMPL humanoid into a motion-set file",
     setup});

}  // namespace
}  // namespace mpyr::apps
