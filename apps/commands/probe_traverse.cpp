// `mpyr probe traverse`: latent traversal of one pyramid level from a bundled clip's start state
// (pyramid/latent_traversal.hpp): each coordinate moved alone over -R .. +R prior standard
// deviations, rolled out closed loop for H_l steps; prints the coordinates ranked by their effect
// on the body positions and the participation ratio (or --json), and with --record writes the top
// coordinates' cells as a trajectory (env i * values + j: the i-th ranked coordinate, offset j)
// for `mpyr render` / `mpyr view`.
#include <cstdio>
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

int probe_traverse(cli::Args& args) {
  const std::string path = args.get_string("pyramid", default_pyramid_path());
  pyramid::TraversalConfig config;
  config.level = static_cast<int>(args.get_int("level", 3, 1, 3));
  const std::string clip = args.get_string("clip", "0");
  config.values = static_cast<int>(args.get_int("values", 5, 2, 65));
  config.range = args.get_double("range", 2.0, 1e-3, 10.0);
  config.steps = static_cast<int>(args.get_int("steps", 0, 0, 3000));
  const int top = static_cast<int>(args.get_int("top", 3, 1, 64));
  const bool json = args.flag("json");
  const ProbeOutputs outputs = parse_probe_outputs(args);
  const auto& record = outputs.record;
  const TeacherOptions options = parse_teacher_options(args, 0);
  args.finish();
  config.seed = options.engine.seed;
  ProbeSetup s = load_probe_setup(path, config.level, options, "probe traverse");
  config.clip = clip_index(*s.motions, clip);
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

const cli::Registrar registrar(
    {"probe traverse",
     "[--pyramid DIR (assets/models/pyramid)] [--level L (3)] [--clip NAME|INDEX (0)] [--values N "
     "(5)] "
     "[--range SIGMA (2)] [--steps S (H_l)] [--json] [--record FILE.traj [--top K (3)]] [--filmstrip FILE.png [--filmstrip-frames N (6)]] "
     "[--motions SET] [--seed K] [--threads T]",
     "latent traversal of a pyramid level: each coordinate over +-R prior sigma, ranked by its "
     "effect",
     probe_traverse});

}  // namespace
}  // namespace mpyr::apps
