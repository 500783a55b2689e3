// Teacher and pyramid loading, and the pyramid's tracking evaluation.
#include "apps/pyramid_setup.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "apps/engine_setup.hpp"
#include "nn/gemm_bf16.hpp"
#include "pyramid/level_controller.hpp"
#include "rl/ppo_config.hpp"
#include "engine/trajectory.hpp"
#include "viz/filmstrip.hpp"
#include "viz/image.hpp"

namespace mpyr::apps {

namespace fs = std::filesystem;

std::string default_teacher_path() {
  return (fs::path(default_model_path()).parent_path() / "models" / "teacher").string();
}

std::string default_pyramid_path() {
  return (fs::path(default_model_path()).parent_path() / "models" / "pyramid").string();
}

rl::GaussianPolicy load_teacher(const std::string& path) {
  const fs::path given(path);
  const fs::path file = fs::is_directory(given) ? given / "policy.ckpt" : given;
  if (!fs::exists(file)) throw std::runtime_error(file.string() + ": no teacher policy there");
  rl::GaussianPolicy teacher = rl::GaussianPolicy::load(nn::Checkpoint::load(file));
  const fs::path config = file.parent_path() / "config.txt";
  nn::MatmulPrecision precision = nn::MatmulPrecision::F32;
  if (fs::exists(config)) precision = rl::load_ppo_config(config.string()).matmul_precision;
  if (precision == nn::MatmulPrecision::BF16 && !nn::bf16_gemm_available())
    precision = nn::MatmulPrecision::F32;
  teacher.set_matmul_precision(precision);
  return teacher;
}

std::string pyramid_checkpoint_path(const std::string& path) {
  const fs::path given(path);
  if (!fs::is_directory(given)) return path;
  for (const char* name : {"pyramid.ckpt", "checkpoint.ckpt"})
    if (fs::exists(given / name)) return (given / name).string();
  throw std::runtime_error(
      path + ": holds neither pyramid.ckpt (an exported pyramid) nor checkpoint.ckpt (a run)");
}

TrackingEvaluation evaluate_pyramid_level(const rl::TrackingEvaluator& evaluator,
                                          pyramid::PyramidModel& model, int level,
                                          pyramid::LatentChoice latent, FailureRule failure,
                                          const std::optional<rl::TrackingRecording>& recording) {
  if (level < 1 || level > model.num_levels())
    throw std::runtime_error("the pyramid has " + std::to_string(model.num_levels()) +
                             " level(s); level " + std::to_string(level) + " asked for");
  pyramid::LevelController controller(model, level, latent);
  return evaluator.evaluate(controller, failure, recording);
}

pyramid::PyramidModel load_probe_pyramid(const std::string& path, int level, const std::string& command) {
  pyramid::PyramidModel model = pyramid::PyramidModel::load(pyramid_checkpoint_path(path));
  if (level > model.num_levels())
    throw cli::UsageError(command + ": " + path + " has " + std::to_string(model.num_levels()) + " level(s)");
  return model;
}

ProbeSetup load_probe_setup(const std::string& path, int level, const TeacherOptions& options,
                            const std::string& command) {
  pyramid::PyramidModel pyramid = load_probe_pyramid(path, level, command);
  engine::Model humanoid = load_model(options.engine);
  auto motions = load_motions(options.motions, humanoid);
  return {std::move(pyramid), std::move(humanoid), std::move(motions),
          tracking_env_config(options, 1)};
}

void add_probe_outputs(CLI::App& app, ProbeOutputs& outputs) {
  cli::add_optional(app, "record", outputs.record, "record the probe's rollouts (a trajectory)",
                    "FILE.traj");
  cli::add_optional(app, "filmstrip", outputs.filmstrip,
                    "draw the recording as one filmstrip row per env (recorded beside it "
                    "without --record)",
                    "FILE.png");
  cli::add_int(app, "filmstrip-frames", outputs.filmstrip_frames, 1, 64,
               "frames of each filmstrip row");
}

void finish_probe_outputs(ProbeOutputs& outputs) {
  if (outputs.filmstrip && !outputs.record)
    outputs.record = std::filesystem::path(*outputs.filmstrip).replace_extension(".traj").string();
}

void write_probe_filmstrip(const ProbeOutputs& outputs, const std::string& command) {
  if (!outputs.filmstrip) return;
  const engine::Trajectory trajectory = engine::read_trajectory(*outputs.record);
  viz::FilmstripOptions options;
  options.frames = viz::frames_evenly(trajectory.frame_count, outputs.filmstrip_frames);
  options.cell_width = 192;
  options.cell_height = 240;
  std::vector<int> envs(static_cast<size_t>(trajectory.env_count));
  for (int e = 0; e < trajectory.env_count; ++e) envs[static_cast<size_t>(e)] = e;
  viz::write_png(viz::render_env_rows(trajectory, options, envs), *outputs.filmstrip);
  std::fprintf(stderr, "%s: filmstrip %s (%d rows of %zu frames)\n", command.c_str(),
               outputs.filmstrip->c_str(), trajectory.env_count, options.frames.size());
}

}  // namespace mpyr::apps
