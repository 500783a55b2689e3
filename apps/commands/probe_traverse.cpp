// `mpyr probe traverse`: latent traversal of one pyramid level from a bundled clip's start state
// (pyramid/latent_traversal.hpp): each coordinate moved alone over -R .. +R prior standard
// deviations, rolled out closed loop for H_l steps; prints the coordinates ranked by their effect
// on the body positions and the participation ratio (or --json), and with --record writes the top
// coordinates' cells as a trajectory (env i * values + j: the i-th ranked coordinate, offset j)
// for `mpyr render` / `mpyr view`.
#include <cstdio>
#include <memory>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/latent_traversal.hpp"

namespace mpyr::apps {
namespace {

int clip_index(const humanoid::MotionLibrary& motions, const std::string& clip) {
  std::string names;
  for (int c = 0; c < motions.clip_count(); ++c) {
    if (motions.clip(c).name == clip || std::to_string(c) == clip) return c;
    names += (c ? ", " : "") + motions.clip(c).name;
  }
  throw cli::UsageError("probe traverse: --clip " + clip + ": no such clip (index or one of " +
                        names + ")");
}

struct TraverseOptions : ProbeOptions<pyramid::TraversalConfig> {
  std::string clip = "0";
  int top = 3;
};

int probe_traverse(TraverseOptions& o) {
  ProbeSetup s = finish_probe_options(o, o.config.level, "probe traverse");
  pyramid::TraversalConfig& config = o.config;
  config.clip = clip_index(*s.motions, o.clip);
  const ProbeOutputs& outputs = o.outputs;
  const auto& record = outputs.record;
  const int top = o.top;
  const bool json = o.json;
  const pyramid::TraversalResult result = pyramid::traverse_latents(
      s.humanoid, s.motions, s.env, s.pyramid, config, record, top);
  write_probe_filmstrip(outputs, "probe traverse");
  if (json) {
    std::printf("%s\n", pyramid::traversal_json(result).c_str());
    return 0;
  }
  std::printf(
      "z%d traversal from %s (t = 0): %d offsets in [-%.1f, %.1f] prior sigma, %d steps per cell\n",
      result.level, s.motions->clip(config.clip).name.c_str(), result.values, result.range,
      result.range, result.steps);
  std::printf("  participation ratio %.2f of %zu coordinates; %d cells fell (root < 0.15 m), %d diverged (left out)\n",
              result.participation_ratio, result.effect_m.size(), result.falls, result.diverged);
  std::printf("  rank  coordinate  effect (mean body displacement, mm)  prior sigma\n");
  for (size_t i = 0; i < result.ranking.size(); ++i) {
    const int k = result.ranking[i];
    std::printf("  %4zu  %10d  %8.2f  %8.4f\n", i + 1, k,
                1e3 * result.effect_m[static_cast<size_t>(k)],
                result.prior_std[static_cast<size_t>(k)]);
  }
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<TraverseOptions>();
  pyramid::TraversalConfig& config = o->config;
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid (an export or a run)", "DIR|FILE");
  cli::add_int(app, "level", config.level, 1, 3, "the level traversed");
  cli::add_string(app, "clip", o->clip, "the clip traversed from", "NAME|INDEX");
  cli::add_int(app, "values", config.values, 2, 65, "offsets of each coordinate");
  cli::add_number(app, "range", config.range, 1e-3, 10.0, "the offsets span +-range prior sigmas");
  cli::default_text(
      cli::add_int(app, "steps", config.steps, 0, 3000, "control steps of each cell (0: H_l)"),
      "H_l, the level's horizon");
  cli::add_int(app, "top", o->top, 1, 64, "the coordinates of largest effect recorded");
  cli::add_flag(app, "json", o->json, "print the result as one JSON object");
  add_probe_outputs(app, o->outputs);
  add_teacher_options(app, o->teacher, 0);
  return [o](const cli::Invocation&) { return probe_traverse(*o); };
}

const cli::Registrar registrar(
    {"probe traverse",
     "latent traversal of a pyramid level: each coordinate over +-R prior sigma, ranked by its "
     "effect",
     setup});

}  // namespace
}  // namespace mpyr::apps
