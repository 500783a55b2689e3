// What the pyramid commands share: the teacher they distil from, where a pyramid is found (an
// exported model directory, a run directory or a checkpoint file) and the level's evaluation.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "apps/cli.hpp"
#include "apps/teacher_setup.hpp"
#include "apps/tracking_eval.hpp"
#include "pyramid/level_controller.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/gaussian_policy.hpp"

namespace mpyr::apps {

// The committed teacher (assets/models/teacher), found like the bundled humanoid.
std::string default_teacher_path();
// The committed pyramid (assets/models/pyramid).
std::string default_pyramid_path();
// The teacher's policy from an exported model directory (policy.ckpt, config.txt for its GEMM
// precision) or a policy file, at its training precision where this CPU has it, else f32.
rl::GaussianPolicy load_teacher(const std::string& path);
// DIR/pyramid.ckpt (an export), DIR/checkpoint.ckpt (a run), or the file itself.
std::string pyramid_checkpoint_path(const std::string& path);
// The pyramid of `path` for a probe of `level`: refused (cli::UsageError naming `command`) when
// it has fewer levels.
pyramid::PyramidModel load_probe_pyramid(const std::string& path, int level, const std::string& command);

// What every probe command loads once its options are read: the pyramid (load_probe_pyramid), the
// humanoid, the motion library and the tracking env's physics settings of options.
struct ProbeSetup {
  pyramid::PyramidModel pyramid;
  engine::Model humanoid;
  std::shared_ptr<const humanoid::MotionLibrary> motions;
  rl::HumanoidEnvConfig env;
};
ProbeSetup load_probe_setup(const std::string& path, int level, const TeacherOptions& options,
                            const std::string& command);
// Runs a probe, reporting its std::invalid_argument (a bad clip, level or setting) as a
// cli::UsageError prefixed with the command.
template <class Probe>
auto run_probe(const std::string& command, Probe&& probe) {
  try {
    return probe();
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(command + ": " + e.what());
  }
}

// The probes' files: --record FILE.traj, --filmstrip FILE.png [--filmstrip-frames N (6)]; a
// filmstrip without --record records beside it (FILE.traj).
struct ProbeOutputs {
  std::optional<std::string> record, filmstrip;
  int filmstrip_frames = 6;
};
void add_probe_outputs(CLI::App& app, ProbeOutputs& outputs);
// After the parse: a filmstrip without --record records beside it.
void finish_probe_outputs(ProbeOutputs& outputs);
// After the probe wrote outputs.record: draws it as one filmstrip row per env (frames spread evenly
// from the first to the last) into outputs.filmstrip, if set, and says so on stderr.
void write_probe_filmstrip(const ProbeOutputs& outputs, const std::string& command);

// What the probe commands (traverse, interpolate, transition, compose) share: the pyramid, the
// probe's own config, --json, the output files and the tracking env's options.
template <class Config>
struct ProbeOptions {
  std::string pyramid = default_pyramid_path();
  Config config;
  bool json = false;
  ProbeOutputs outputs;
  TeacherOptions teacher;
};
// After the parse: finishes the outputs and the env's options, seeds the probe with --seed and
// loads what it runs on for `level` (load_probe_setup).
template <class Config>
ProbeSetup finish_probe_options(ProbeOptions<Config>& o, int level, const std::string& command) {
  finish_probe_outputs(o.outputs);
  finish_teacher_options(o.teacher);
  o.config.seed = o.teacher.engine.seed;
  return load_probe_setup(o.pyramid, level, o.teacher, command);
}

// Level `level` of a pyramid as the tracking controller (encoder mean, or a posterior sample).
TrackingEvaluation evaluate_pyramid_level(
    const rl::TrackingEvaluator& evaluator, pyramid::PyramidModel& model, int level,
    pyramid::LatentChoice latent, FailureRule failure,
    const std::optional<rl::TrackingRecording>& recording = std::nullopt);

}  // namespace mpyr::apps
