// `mpyr probe transition`: one closed-loop rollout through a pyramid level that tracks a sequence
// of clips, switching every S control steps, each clip re-anchored where its segment starts
// (pyramid/latent_transition.hpp); prints per segment whether it fell, the body distance to the
// segment's reference after H_M steps and the root speed (or --json); --record writes the
// rollout with the reference as a ghost for `mpyr render` / `mpyr view`.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/latent_transition.hpp"

namespace mpyr::apps {
namespace {

using TransitionOptions = ProbeOptions<pyramid::TransitionConfig>;

int probe_transition(TransitionOptions& o) {
  ProbeSetup s = finish_probe_options(o, o.config.level, "probe transition");
  const pyramid::TransitionConfig& config = o.config;
  const ProbeOutputs& outputs = o.outputs;
  const auto& record = outputs.record;
  const bool json = o.json;
  const pyramid::TransitionResult result = run_probe("probe transition", [&] {
    return pyramid::transition_latents(s.humanoid, s.motions, s.env, s.pyramid, config, record);
  });
  write_probe_filmstrip(outputs, "probe transition");
  if (json) {
    std::printf("%s\n", pyramid::transition_json(result).c_str());
    return 0;
  }
  std::printf("z%d transition, %d steps per segment (H = %d): %s", result.level,
              result.segment_steps, result.horizon,
              result.stable ? "stable (no segment fell)\n" : "not stable");
  if (!result.stable && result.diverged_at > 0)
    std::printf(" (the physics diverged at step %d)", result.diverged_at);
  if (!result.stable) std::printf("\n");
  std::printf(
      "  segment  clip    steps      turn (deg)  fell  min root (m)  distance after H (mm)  "
      "root speed (m/s)  reference speed\n");
  for (size_t i = 0; i < result.segments.size(); ++i) {
    const pyramid::TransitionSegment& s = result.segments[i];
    std::printf("  %7zu  %-6s  %4d-%-4d  %10.1f  %4s  %12.3f  %21.1f  %16.3f  %15.3f\n", i + 1,
                s.clip.c_str(), s.first_step, s.end_step, s.anchor_yaw * 57.29577951308232,
                s.diverged          ? "div."
                : s.features.fell() ? "yes"
                                    : "no",
                s.features.min_root_height, 1e3 * s.distance, s.features.root_speed,
                s.reference_root_speed);
  }
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<TransitionOptions>();
  pyramid::TransitionConfig& config = o->config;
  cli::add_string(app, "pyramid", o->pyramid, "the pyramid (an export or a run)", "DIR|FILE");
  cli::add_int(app, "level", config.level, 1, 3, "the level whose latents track the clips");
  cli::add_string(app, "clips", config.clips, "the clips in turn", "A,B,...");
  cli::add_int(app, "segment-steps", config.segment_steps, 1, 3000,
               "control steps before the next clip");
  cli::add_flag(app, "json", o->json, "print the result as one JSON object");
  add_probe_outputs(app, o->outputs);
  add_teacher_options(app, o->teacher, 0);
  return [o](const cli::Invocation&) { return probe_transition(*o); };
}

const cli::Registrar registrar(
    {"probe transition",
     "one rollout tracking a sequence of clips through level-M latents, switching every S steps",
     setup});

}  // namespace
}  // namespace mpyr::apps
