// `mpyr probe compose`: clip A's coarse context at level C with clip B's edits at a finer level m
// (pyramid/latent_composition.hpp): from clip A's start, one env per weight w adds
// w (q_m(B) - q_m(A)) to each decoded z_m under A's z_C; beside them, clip B tracked at level m
// alone. Prints per weight the motion features, the distances to both references and the share
// of each feature inherited from B's source (or --json); --record writes the composed rollouts
// (env i = weight i) for `mpyr render` / `mpyr view`.
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/latent_composition.hpp"

namespace mpyr::apps {
namespace {

void print_row(const char* label, const pyramid::ComposedRollout& r) {
  std::printf("  %-8s  %10.3f  %11.3f  %6.3f  %6.3f  %12.3f  %9.1f  %9.1f  ", label,
              r.features.root_speed, r.features.root_height, r.features.left_hand_height,
              r.features.right_hand_height, r.features.foot_contact, 1e3 * r.distance_a,
              1e3 * r.distance_b);
  if (r.diverged())
    std::printf("diverged at step %d\n", r.diverged_at);
  else
    std::printf("%s\n", r.features.fell() ? "fell" : "up");
}

using ComposeOptions = ProbeOptions<pyramid::CompositionConfig>;

int probe_compose(ComposeOptions& o) {
  ProbeSetup s = finish_probe_options(o, o.config.context_level, "probe compose");
  const pyramid::CompositionConfig& config = o.config;
  const ProbeOutputs& outputs = o.outputs;
  const auto& record = outputs.record;
  const bool json = o.json;
  const pyramid::CompositionResult result = run_probe("probe compose", [&] {
    return pyramid::compose_latents(s.humanoid, s.motions, s.env, s.pyramid, config, record);
  });
  write_probe_filmstrip(outputs, "probe compose");
  if (json) {
    std::printf("%s\n", pyramid::composition_json(result).c_str());
    return 0;
  }
  std::printf(
      "z%d context of %s with z%d edits from %s, from %s (t = 0), %d steps; %s re-anchored by "
      "%.1f deg\n",
      result.context_level, result.clip_a.c_str(), result.edit_level, result.clip_b.c_str(),
      result.clip_a.c_str(), result.steps, result.clip_b.c_str(),
      result.anchor_yaw * 57.29577951308232);
  std::printf(
      "  weight    root speed  root height  L hand  R hand  foot contact  to A (mm)  to B (mm)\n");
  char label[32];
  for (const pyramid::ComposedRollout& r : result.rollouts) {
    std::snprintf(label, sizeof(label), "%.3g", r.weight);
    print_row(label, r);
  }
  std::snprintf(label, sizeof(label), "z%d %s", result.edit_level, "B");
  print_row(label, result.source);
  std::printf("  share of the way from A's context (weight 0) to B's z%d source, per feature:\n",
              result.edit_level);
  std::printf("  weight    root speed  root height  L hand  R hand  foot contact\n");
  for (const pyramid::ComposedRollout& r : result.rollouts) {
    std::printf("  %-8.3g", r.weight);
    const int widths[] = {12, 13, 8, 8, 14};
    for (int f = 0; f < pyramid::kFeatureCount; ++f) {
      const double v = r.inherited[static_cast<size_t>(f)];
      if (std::isfinite(v))
        std::printf("%*.2f", widths[f], v);
      else
        std::printf("%*s", widths[f], "-");
    }
    std::printf("\n");
  }
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<ComposeOptions>();
  pyramid::CompositionConfig& config = o->config;
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid (an export or a run)", "DIR|FILE");
  cli::add_int(app, "context-level", config.context_level, 2, 3, "the level of A's context");
  cli::add_int(app, "edit-level", config.edit_level, 1, 2, "the level of B's edits");
  cli::add_string(app, "clips", config.clips, "clips A and B", "A,B");
  cli::add_numbers(app, "weights", config.weights, "weights of B's edits, one rollout each");
  cli::add_int(app, "steps", config.steps, 1, 3000, "control steps of each rollout");
  cli::add_flag(app, "json", o->json, "print the result as one JSON object");
  add_probe_outputs(app, o->outputs);
  add_teacher_options(app, o->teacher, 0);
  return [o](const cli::Invocation&) { return probe_compose(*o); };
}

const cli::Registrar registrar(
    {"probe compose",
     "latent composition: clip A's level-C context with clip B's level-M edits, decoded closed "
     "loop from clip A's start",
     setup});

}  // namespace
}  // namespace mpyr::apps
