// motionpyramid.replay_hash (the replay of `mpyr replay-hash`, apps/replay.hpp), the thread count
// of the pyramid's calls and the bundled paths; and option_words, which turns keyword arguments
// into the commands' option words.
#include <pybind11/stl.h>

#include <cstdio>

#include "apps/cli.hpp"
#include "apps/engine_setup.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/replay.hpp"
#include "apps/teacher_setup.hpp"
#include "python/bindings.hpp"

namespace mpyr::python {

std::vector<std::string> option_words(const py::kwargs& options) {
  std::vector<std::string> words;
  for (const auto& [key, value] : options) {
    std::string name = py::str(key).cast<std::string>();
    for (char& c : name)
      if (c == '_') c = '-';
    if (value.is_none() || (py::isinstance<py::bool_>(value) && !value.cast<bool>())) continue;
    words.push_back("--" + name);
    if (!py::isinstance<py::bool_>(value)) words.push_back(py::str(value).cast<std::string>());
  }
  return words;
}

void bind_replay(py::module_& m) {
  m.def(
      "replay_hash",
      [](long envs, long steps, const py::kwargs& options) {
        if (envs < 1)
          throw py::value_error("replay_hash: envs expects an integer >= 1, got " +
                                std::to_string(envs));
        if (steps < 0)
          throw py::value_error("replay_hash: steps expects an integer >= 0, got " +
                                std::to_string(steps));
        apps::EngineOptions engine;
        cli::parse_words("replay_hash", option_words(options),
                         [&](CLI::App& app) { apps::add_engine_options(app, engine); });
        apps::finish_engine_options(engine);
        apps::ReplayOptions replay;
        replay.envs = static_cast<int>(envs);
        replay.steps = steps;
        apps::ReplayResult result;
        {
          py::gil_scoped_release release;
          result = apps::run_replay(engine, replay);
        }
        char hash[17];
        std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(result.hash));
        return std::string(hash);
      },
      py::arg("envs") = 16, py::arg("steps") = 1000,
      "The final state hash of `mpyr replay-hash --envs ENVS --steps STEPS` with the same options "
      "(seed=1, threads=1, precision=\"float\", model=..., gain_scale=..., dt=..., "
      "no_contacts=True, ...): 16 hex digits, the line the command prints");
  m.def(
      "set_num_threads",
      [](int threads) {
        if (threads < 1)
          throw py::value_error("set_num_threads: threads expects an integer >= 1, got " +
                                std::to_string(threads));
        apps::set_thread_count(threads);
      },
      py::arg("threads"),
      "Threads of the pyramid's calls (nn's GEMMs and loops, the engine's OpenMP blocks); "
      "VectorEnv steps at its own threads=");
  m.def("default_pyramid_path", &apps::default_pyramid_path, "the committed pyramid's directory");
  m.def("default_motions_path", &apps::default_motion_set_path, "the bundled motion set");
  m.def("default_model_path", &apps::default_model_path, "the bundled SMPL humanoid (MJCF)");
}

}  // namespace mpyr::python
