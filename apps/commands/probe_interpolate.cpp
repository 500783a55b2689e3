// `mpyr probe interpolate`: latent interpolation between two clips at one pyramid level
// (pyramid/latent_interpolation.hpp): from clip A's start state, one env per alpha decodes
// (1 - alpha) z_A + alpha z_B, the tracking encoder's means for both clips against its own state;
// prints per alpha the motion features and the distances to both references, and per feature
// its Spearman correlation with alpha and largest jump (or --json); --record writes the rollout
// (env i = alpha i) for `mpyr render` / `mpyr view`.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/latent_interpolation.hpp"

namespace mpyr::apps {
namespace {

int probe_interpolate(cli::Args& args) {
  const std::string path = args.get_string("pyramid", default_pyramid_path());
  pyramid::InterpolationConfig config;
  config.level = static_cast<int>(args.get_int("level", 1, 1, 3));
  config.clips = args.get_string("clips", config.clips);
  config.alphas = args.get_doubles("alphas", config.alphas);
  config.steps = static_cast<int>(args.get_int("steps", config.steps, 1, 3000));
  const bool json = args.flag("json");
  const ProbeOutputs outputs = parse_probe_outputs(args);
  const auto& record = outputs.record;
  const TeacherOptions options = parse_teacher_options(args, 0);
  args.finish();
  config.seed = options.engine.seed;
  ProbeSetup s = load_probe_setup(path, config.level, options, "probe interpolate");
  const pyramid::InterpolationResult result = run_probe("probe interpolate", [&] {
    return pyramid::interpolate_latents(s.humanoid, s.motions, s.env, s.pyramid, config, record);
  });
  write_probe_filmstrip(outputs, "probe interpolate");
  if (json) {
    std::printf("%s\n", pyramid::interpolation_json(result).c_str());
    return 0;
  }
  std::printf(
      "z%d interpolation %s -> %s from %s (t = 0), %d steps (H = %d); %s re-anchored by %.1f deg\n",
      result.level, result.clip_a.c_str(), result.clip_b.c_str(), result.clip_a.c_str(),
      result.steps, result.horizon, result.clip_b.c_str(), result.anchor_yaw * 57.29577951308232);
  std::printf(
      "  alpha  root speed  root height  L hand  R hand  foot contact  to A (mm)  to B (mm)  "
      "fell\n");
  for (const pyramid::AlphaRollout& r : result.rollouts) {
    std::printf("  %5.3f  %10.3f  %11.3f  %6.3f  %6.3f  %12.3f  %9.1f  %9.1f  ", r.alpha,
                r.features.root_speed, r.features.root_height, r.features.left_hand_height,
                r.features.right_hand_height, r.features.foot_contact, 1e3 * r.distance_a,
                1e3 * r.distance_b);
    if (r.diverged())
      std::printf("diverged at step %d (figures over the %d steps before)\n", r.diverged_at,
                  r.features.steps);
    else
      std::printf("%s\n", r.features.fell() ? "yes" : "no");
  }
  std::printf("  over the %d alphas that did not diverge:\n", result.trend_alphas);
  std::printf("  %-20s  spearman  largest jump  between alphas  share of all change\n", "quantity");
  for (const pyramid::AlphaTrend& t : result.trends)
    std::printf("  %-20s  %8.3f  %12.4g  %5.3f-%5.3f  %19.2f\n", t.name.c_str(), t.spearman,
                t.largest_jump, t.jump_from, t.jump_to, t.jump_share);
  return 0;
}

const cli::Registrar registrar(
    {"probe interpolate",
     "[--pyramid DIR (assets/models/pyramid)] [--level M (1)] [--clips A,B (35_17,80_10)] "
     "[--alphas 0,0.25,0.5,0.75,1] [--steps S (30)] [--json] [--record FILE.traj] [--filmstrip FILE.png [--filmstrip-frames N (6)]] "
     "[--motions SET] [--seed K] [--threads T]",
     "latent interpolation between two clips' level-M latents, decoded closed loop from clip A's "
     "start",
     probe_interpolate});

}  // namespace
}  // namespace mpyr::apps
