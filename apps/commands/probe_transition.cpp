// `mpyr probe transition`: one closed-loop rollout through a pyramid level that tracks a sequence
// of clips, switching every S control steps, each clip re-anchored where its segment starts
// (pyramid/latent_transition.hpp); prints per segment whether it fell, the body distance to the
// segment's reference after H_M steps and the root speed (or --json); --record writes the
// rollout with the reference as a ghost for `mpyr render` / `mpyr view`.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "pyramid/latent_transition.hpp"

namespace mpyr::apps {
namespace {

int probe_transition(cli::Args& args) {
  const std::string path = args.get_string("pyramid", default_pyramid_path());
  pyramid::TransitionConfig config;
  config.level = static_cast<int>(args.get_int("level", 1, 1, 3));
  config.clips = args.get_string("clips", config.clips);
  config.segment_steps =
      static_cast<int>(args.get_int("segment-steps", config.segment_steps, 1, 3000));
  const bool json = args.flag("json");
  const ProbeOutputs outputs = parse_probe_outputs(args);
  const auto& record = outputs.record;
  const TeacherOptions options = parse_teacher_options(args, 0);
  args.finish();
  config.seed = options.engine.seed;
  ProbeSetup s = load_probe_setup(path, config.level, options, "probe transition");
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

const cli::Registrar registrar(
    {"probe transition",
     "[--pyramid DIR (assets/models/pyramid)] [--level M (1)] [--clips A,B,.. "
     "(35_17,80_10,35_17,16_07,35_17)] [--segment-steps S (30)] [--json] [--record FILE.traj] [--filmstrip FILE.png [--filmstrip-frames N (6)]] "
     "[--motions SET] [--seed K] [--threads T]",
     "one rollout tracking a sequence of clips through level-M latents, switching every S steps",
     probe_transition});

}  // namespace
}  // namespace mpyr::apps
