// `mpyr probe bench`: the multi-level editing benchmark (pyramid/editing_benchmark.hpp) on the
// bundled clips with fixed seeds: per level, interpolation monotonicity and jump share, transition
// upright and match rates with the median match time over every ordered pair of the transition
// clips, edit locality with its decay curve, and traversal effect sizes with the participation
// ratio. Prints the table (or --json); --quick runs a small version (CI).
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "apps/tracking_eval.hpp"
#include "pyramid/editing_benchmark.hpp"

namespace mpyr::apps {
namespace {

std::string cell(const char* format, double v) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), format, v);
  return text;
}

void print_table(const pyramid::EditingBenchmark& b, const pyramid::EditingBenchmarkConfig& c) {
  std::printf(
      "editing benchmark: %zu interpolation pairs x %zu alphas, %zu transition clips (segments of "
      "%d steps, match window %d), %zu edit clips x %d edits of %.3g prior sigmas, traversal from "
      "%s\n",
      c.interpolation_pairs.size(), c.alphas.size(), c.transition_clips.size(), c.segment_steps,
      c.match_window, c.edit_clips.size(), c.edit_directions, c.edit_size,
      c.traversal_clip.c_str());
  std::printf(
      "  level  H  | interp: monotone  jump share | transition: upright  matched  median s | "
      "edit: steps  settled  peak mm | traversal: top mm  median mm  PR\n");
  for (const pyramid::LevelEditingScores& s : b.levels) {
    const double pairs = s.transitions > 0 ? s.transitions : NAN;
    std::printf("  z%d    %2d  | %16s  %10s | %19s  %7s  %8s | %11s  %7s  %7s | %16s  %9s  %5s\n",
                s.level, s.horizon, cell("%.3f", s.monotonicity).c_str(),
                cell("%.3f", s.jump_share).c_str(), cell("%.1f %%", 100.0 * s.upright / pairs).c_str(),
                cell("%.1f %%", 100.0 * s.matched / pairs).c_str(),
                cell("%.2f", s.median_match_s).c_str(), cell("%.1f", s.mean_locality_steps).c_str(),
                (std::to_string(s.settled) + "/" + std::to_string(s.edits)).c_str(),
                cell("%.1f", 1e3 * s.edit_peak_m).c_str(),
                cell("%.1f", s.top_effects_m.empty() ? NAN : 1e3 * s.top_effects_m[0]).c_str(),
                cell("%.2f", 1e3 * s.median_effect_m).c_str(),
                cell("%.1f", s.participation_ratio).c_str());
  }
}

struct BenchOptions {
  std::string pyramid = default_pyramid_path(), clips = "training";
  bool json = false, quick = false;
  pyramid::EditingBenchmarkConfig config;
  TeacherOptions teacher;
};

int probe_bench(BenchOptions& o) {
  const std::string& path = o.pyramid;
  const bool json = o.json, quick = o.quick;
  const std::string& clips = o.clips;
  pyramid::EditingBenchmarkConfig& config = o.config;
  TeacherOptions& options = o.teacher;
  finish_teacher_options(options);
  config.seed = options.engine.seed;
  if (quick) {
    config.interpolation_pairs.resize(1);
    config.edit_clips.resize(1);
    config.edit_directions = 4;
    config.edit_window = 30;
    config.interpolation_steps = 20;
  }
  ProbeSetup s = load_probe_setup(path, 0, options, "probe bench");
  const std::vector<int> chosen =
      select_clip_indices(clips, *s.motions, held_out_clips(options, *s.motions));
  for (const int c : chosen) config.transition_clips.push_back(s.motions->clip(c).name);
  if (quick && config.transition_clips.size() > 3) config.transition_clips.resize(3);
  const pyramid::EditingBenchmark result = run_probe("probe bench", [&] {
    return pyramid::run_editing_benchmark(
        s.humanoid, s.motions, s.env, s.pyramid, config,
        [](const std::string& line) { std::fprintf(stderr, "probe bench: %s\n", line.c_str()); });
  });
  if (json)
    std::printf("%s\n", pyramid::editing_benchmark_json(result, config).c_str());
  else
    print_table(result, config);
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid (an export or a run)", "DIR|FILE");
  cli::add_string(app, "clips", o->clips, "the transition clips: training, all or NAME,NAME...",
                  "CLIPS");
  cli::add_number(app, "edit-size", o->config.edit_size, 0.0, 100.0,
                  "size of the edits, in prior sigmas");
  cli::add_flag(app, "quick", o->quick, "one pair, one clip, four directions: a quick check");
  cli::add_flag(app, "json", o->json, "print the results as one JSON object");
  add_teacher_options(app, o->teacher, 0);
  return [o](const cli::Invocation&) { return probe_bench(*o); };
}

const cli::Registrar registrar(
    {"probe bench",
     "the multi-level editing benchmark: interpolation, transition, edit locality and traversal "
     "per pyramid level",
     setup});

}  // namespace
}  // namespace mpyr::apps
