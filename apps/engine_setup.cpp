// Shared engine options of the simulation commands.
#include "apps/engine_setup.hpp"

#include <omp.h>
#include <unistd.h>

#include <filesystem>

#include "engine/mjcf_loader.hpp"
#include "nn/gemm.hpp"

namespace mpyr::apps {

std::string default_model_path() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  // build/<preset>/bin/mpyr -> repository root three levels up; also accept an installed layout.
  for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path()) {
    const fs::path candidate = dir / "assets" / "smpl_humanoid.xml";
    if (fs::exists(candidate, ec)) return candidate.string();
  }
#ifdef MPYR_SOURCE_DIR
  return std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml";
#else
  return "assets/smpl_humanoid.xml";
#endif
}

void add_engine_options(CLI::App& app, EngineOptions& o) {
  if (o.model_path.empty()) o.model_path = default_model_path();
  cli::add_string(app, "model", o.model_path, "the humanoid (MJCF)", "FILE");
  cli::add_choice(app, "precision", o.precision, {"float", "double"},
                  "the simulation's floating-point type");
  cli::add_int(app, "threads", o.threads, 1, 1024, "threads of the simulation and the networks");
  cli::add_int(app, "seed", o.seed, 0, 1L << 62, "seed of the run's random draws");
  cli::add_number(app, "gain-scale", o.config.gain_scale, 0.0, 1e3, "scale of the PD gains");
  cli::add_number(app, "dt", o.config.timestep, 1e-5, 0.1, "physics timestep in seconds");
  cli::add_int(app, "max-contacts", o.config.max_contacts, 0, 4096,
               "contact slots per env: 0 keeps every contact; N caps them, the deepest kept and the rest "
               "counted as overflow");
  cli::add_int(app, "substeps", o.config.substeps, 1, 64,
               "substeps a lane takes for a step in which a joint would turn more than --substep-angle "
               "(1: never)");
  cli::add_number(app, "substep-angle", o.config.substep_angle, 1e-3, 1e3,
                  "rad a joint may turn in one step before its lane substeps");
  cli::add_number(app, "max-angular-speed", o.config.max_angular_speed, 1.0, 1e6,
                  "rad/s beyond which a joint's lane is flagged as diverged and frozen");
  cli::add_flag(
      app, "no-contacts", [&o] { o.config.contacts = false; },
      "no contacts at all (ground included)");
  cli::add_flag(
      app, "no-self-collision", [&o] { o.config.self_collision = false; },
      "no contacts between the humanoid's own bodies");
}

void finish_engine_options(const EngineOptions& options) { set_thread_count(options.threads); }

void set_thread_count(int threads) {
  omp_set_num_threads(threads);
  nn::set_num_threads(threads);
}

engine::Model load_model(const EngineOptions& options) { return engine::load_mjcf(options.model_path); }

}  // namespace mpyr::apps
