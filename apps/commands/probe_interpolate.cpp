// `mpyr probe interpolate`: latent interpolation between two clips at one pyramid level
// (pyramid/latent_interpolation.hpp): from clip A's start state, one env per alpha decodes
// (1 - alpha) z_A + alpha z_B, the tracking encoder's means for both clips against its own state;
// prints per alpha the motion features and the distances to both references, and per feature
// its Spearman correlation with alpha and largest jump (or --json); --record writes the rollout
// (env i = alpha i) for `mpyr render` / `mpyr view`.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/latent_interpolation.hpp"

namespace mpyr::apps {
namespace {

using InterpolateOptions = ProbeOptions<pyramid::InterpolationConfig>;

int probe_interpolate(InterpolateOptions& o) {
  ProbeSetup s = finish_probe_options(o, o.config.level, "probe interpolate");
  const pyramid::InterpolationConfig& config = o.config;
  const ProbeOutputs& outputs = o.outputs;
  const auto& record = outputs.record;
  const bool json = o.json;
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

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<InterpolateOptions>();
  pyramid::InterpolationConfig& config = o->config;
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid (an export or a run)", "DIR|FILE");
  cli::add_int(app, "level", config.level, 1, 3, "the level whose latents are interpolated");
  cli::add_string(app, "clips", config.clips, "clips A and B", "A,B");
  cli::add_numbers(app, "alphas", config.alphas,
                   "the blends from A (0) to B (1), one rollout each");
  cli::add_int(app, "steps", config.steps, 1, 3000, "control steps of each rollout");
  cli::add_flag(app, "json", o->json, "print the result as one JSON object");
  add_probe_outputs(app, o->outputs);
  add_teacher_options(app, o->teacher, 0);
  return [o](const cli::Invocation&) { return probe_interpolate(*o); };
}

const cli::Registrar registrar(
    {"probe interpolate",
     "latent interpolation between two clips' level-M latents, decoded closed loop from clip A's "
     "start",
     setup});

}  // namespace
}  // namespace mpyr::apps
