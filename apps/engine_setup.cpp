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

EngineOptions parse_engine_options(cli::Args& args) {
  EngineOptions o;
  o.model_path = args.get_string("model", default_model_path());
  o.precision = args.get_choice("precision", "float", {"float", "double"});
  o.threads = static_cast<int>(args.get_int("threads", 1, 1, 1024));
  o.seed = static_cast<std::uint64_t>(args.get_int("seed", 1, 0, 1L << 62));
  o.config.gain_scale = args.get_double("gain-scale", 1.0, 0.0, 1e3);
  o.config.timestep = args.get_double("dt", 1.0 / 120.0, 1e-5, 0.1);
  if (args.flag("no-contacts")) o.config.contacts = false;
  if (args.flag("no-self-collision")) o.config.self_collision = false;
  set_thread_count(o.threads);
  return o;
}

void set_thread_count(int threads) {
  omp_set_num_threads(threads);
  nn::set_num_threads(threads);
}

engine::Model load_model(const EngineOptions& options) { return engine::load_mjcf(options.model_path); }

}  // namespace mpyr::apps
