// motionpyramid.VectorEnv: a batched task env in Gymnasium's vector-env conventions, whose
// observations, rewards, flags and info arrays are read-only NumPy views of the env's own buffers
// (overwritten by the next reset() or step(); .copy() keeps them) and whose actions are read in
// place from the caller's float32 C-contiguous [num_envs, action_dim] array.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <mutex>
#include <optional>

#include "engine/batch_state.hpp"
#include "python/bindings.hpp"
#include "python/numpy_views.hpp"
#include "python/task_env.hpp"

namespace mpyr::python {
namespace {

class VectorEnv {
 public:
  VectorEnv(const std::string& task, const std::vector<std::string>& options)
      : env_(task, options) {}

  TaskEnv& env() { return env_; }
  const rl::HumanoidEnv& humanoid() const { return env_.env(); }
  int num_envs() const { return env_.env().num_envs(); }
  int obs_dim() const { return env_.env().obs_dim(); }
  int action_dim() const { return env_.env().action_dim(); }

  // Runs one reset or step with the GIL released; a second Python thread calling in meanwhile
  // gets a RuntimeError instead of racing the first on the env's buffers.
  template <class Call>
  rl::VecEnvStep run(const char* what, Call call) {
    std::unique_lock lock(busy_, std::try_to_lock);
    if (!lock) throw std::runtime_error(std::string(what) + ": the env is busy in another thread");
    py::gil_scoped_release release;
    return call();
  }

  bool started = false;
  uintptr_t last_actions = 0;  // where the last step() read its actions

 private:
  TaskEnv env_;
  std::mutex busy_;
};

// The info dict of a reset or step: decision_mask always; guide_actions and decision_columns
// where the env has them; after a step, final_observation and _final_observation.
py::dict info_of(VectorEnv& env, const rl::VecEnvStep& step, py::handle self, bool stepped) {
  const py::ssize_t n = env.num_envs(), a = env.action_dim();
  py::dict info;
  info["decision_mask"] = bool_view(step.decision_mask.data(), {n}, self);
  if (!step.guide_actions.empty())
    info["guide_actions"] = float_view(step.guide_actions.data(), {n, a}, self);
  if (!step.decision_columns.empty())
    info["decision_columns"] = bool_view(step.decision_columns.data(), {n, a}, self);
  if (stepped) {
    info["final_observation"] =
        float_view(step.final_observations.data(), {n, env.obs_dim()}, self);
    py::array_t<bool> ended(n);
    bool* out = ended.mutable_data();
    for (py::ssize_t e = 0; e < n; ++e)
      out[e] = step.terminated[static_cast<size_t>(e)] || step.truncated[static_cast<size_t>(e)];
    info["_final_observation"] = ended;
  }
  return info;
}

py::array observations_of(VectorEnv& env, const rl::VecEnvStep& step, py::handle self) {
  return float_view(step.observations.data(), {env.num_envs(), env.obs_dim()}, self);
}

// [num_envs, count] over the batch state's coordinate-major [count, stride] array.
py::array state_view(VectorEnv& env, const float* data, int count, py::handle self) {
  const py::ssize_t f = sizeof(float);
  return float_view(data, {env.num_envs(), count}, self, false,
                    {f, f * env.humanoid().state().stride});
}

std::string hex(uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(value));
  return text;
}

constexpr const char* kDoc = R"(A batch of humanoid task envs stepped together (docs/python.md).

VectorEnv(task="tracking"|"speed"|"reach"|"strike", interface="raw"|"z1"|"z2"|"z3"|"residual"|"moi",
          num_envs=16, threads=1, seed=1, pyramid=None, motions=None, **options)

tracking is set up as `mpyr train teacher` sets its env up, the other tasks as `mpyr train task`.
pyramid: the frozen pyramid of a latent interface (default: assets/models/pyramid); motions: the
motion set (default: data/motions/cmu.motionset). Further keywords are the commands' options with
'-' written '_': episode_steps=300, gain_scale=..., held_out="none", dt=..., no_contacts=True.

reset(seed=None) -> (obs, info); step(actions) -> (obs, reward, terminated, truncated, info), with
automatic reset: the arrays are read-only views of the env's buffers, overwritten by the next call.)";

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<VectorEnv>(m, "VectorEnv", kDoc)
      .def(py::init([](const std::string& task, const std::string& interface, long num_envs,
                       long threads, long long seed, const py::object& pyramid,
                       const py::object& motions, const py::kwargs& options) {
             if (num_envs < 1)
               throw py::value_error("VectorEnv: num_envs expects an integer >= 1, got " +
                                     std::to_string(num_envs));
             if (threads < 1)
               throw py::value_error("VectorEnv: threads expects an integer >= 1, got " +
                                     std::to_string(threads));
             std::vector<std::string> words = {"--interface", interface,
                                               "--envs",      std::to_string(num_envs),
                                               "--threads",   std::to_string(threads),
                                               "--seed",      std::to_string(seed)};
             // paths as str() gives them (str or os.PathLike)
             if (!pyramid.is_none()) words.insert(words.end(), {"--pyramid", py::str(pyramid)});
             if (!motions.is_none()) words.insert(words.end(), {"--motions", py::str(motions)});
             for (std::string& word : option_words(options)) words.push_back(std::move(word));
             py::gil_scoped_release release;  // loading motions and models takes a moment
             return std::make_unique<VectorEnv>(task, words);
           }),
           py::arg("task") = "tracking", py::arg("interface") = "raw", py::arg("num_envs") = 16,
           py::arg("threads") = 1, py::arg("seed") = 1, py::arg("pyramid") = py::none(),
           py::arg("motions") = py::none())
      .def(
          "reset",
          [](py::object self, std::optional<long long> seed, const py::object& /*options*/) {
            VectorEnv& env = self.cast<VectorEnv&>();
            if (seed && *seed < 0)
              throw py::value_error("VectorEnv.reset: seed expects an integer >= 0, got " +
                                    std::to_string(*seed));
            const uint64_t s = seed ? static_cast<uint64_t>(*seed) : env.env().seed();
            const rl::VecEnvStep step =
                env.run("VectorEnv.reset", [&] { return env.env().reset(s); });
            env.started = true;
            return py::make_tuple(observations_of(env, step, self),
                                  info_of(env, step, self, false));
          },
          py::arg("seed") = py::none(), py::arg("options") = py::none(),
          "Starts every env on a new episode; None: the env's seed. -> (obs, info)")
      .def(
          "step",
          [](py::object self, py::handle actions) {
            VectorEnv& env = self.cast<VectorEnv&>();
            const py::array checked = float_rows(actions, "VectorEnv.step: actions", env.num_envs(),
                                                 env.action_dim(), Layout::Require);
            if (!env.started) throw std::runtime_error("VectorEnv.step: call reset() first");
            const float* data = static_cast<const float*>(checked.data());
            env.last_actions = reinterpret_cast<uintptr_t>(data);
            const rl::VecEnvStep step =
                env.run("VectorEnv.step", [&] { return env.env().step(data); });
            const py::ssize_t n = env.num_envs();
            return py::make_tuple(
                observations_of(env, step, self), float_view(step.rewards.data(), {n}, self),
                bool_view(step.terminated.data(), {n}, self),
                bool_view(step.truncated.data(), {n}, self), info_of(env, step, self, true));
          },
          py::arg("actions"),
          "actions: float32 C-contiguous [num_envs, action_dim], read in place (rows of envs "
          "whose decision_mask is False are ignored). -> (obs, reward, terminated, truncated, "
          "info)")
      .def(
          "close", [](VectorEnv&) {}, "Nothing to release (Gymnasium's API)")
      .def(
          "state_hash",
          [](VectorEnv& env) { return hex(engine::batch_state_hash(env.humanoid().state())); },
          "engine::batch_state_hash of the batch state, as `mpyr replay-hash` prints it")
      .def(
          "episode_stats",
          [](VectorEnv& env) {
            const rl::HumanoidEnv::EpisodeStats& s = env.humanoid().episode_stats();
            py::dict stats;
            stats["episodes"] = s.episodes;
            stats["terminated"] = s.terminated;
            stats["truncated"] = s.truncated;
            stats["flagged"] = s.flagged;
            stats["mean_length"] = s.episodes ? s.length_sum / s.episodes : 0.0;
            stats["mean_return"] = s.episodes ? s.return_sum / s.episodes : 0.0;
            return stats;
          },
          "Completed episodes since construction or clear_episode_stats()")
      .def("clear_episode_stats", [](VectorEnv& env) { env.env().clear_episode_stats(); })
      .def_property_readonly("num_envs", &VectorEnv::num_envs)
      .def_property_readonly("obs_dim", &VectorEnv::obs_dim)
      .def_property_readonly("action_dim", &VectorEnv::action_dim)
      .def_property_readonly(
          "observation_shape",
          [](VectorEnv& env) { return py::make_tuple(env.num_envs(), env.obs_dim()); })
      .def_property_readonly(
          "action_shape",
          [](VectorEnv& env) { return py::make_tuple(env.num_envs(), env.action_dim()); })
      .def_property_readonly("single_observation_shape",
                             [](VectorEnv& env) { return py::make_tuple(env.obs_dim()); })
      .def_property_readonly("single_action_shape",
                             [](VectorEnv& env) { return py::make_tuple(env.action_dim()); })
      .def_property_readonly("task", [](VectorEnv& env) { return env.env().task(); })
      .def_property_readonly("interface", [](VectorEnv& env) { return env.env().interface(); })
      .def_property_readonly("pyramid",
                             [](VectorEnv& env) -> py::object {
                               if (env.env().pyramid_path().empty()) return py::none();
                               return py::str(env.env().pyramid_path());
                             })
      .def_property_readonly("threads", [](VectorEnv& env) { return env.env().threads(); })
      .def_property_readonly("seed", [](VectorEnv& env) { return env.env().seed(); })
      .def_property_readonly(
          "decision_horizon",
          [](VectorEnv& env) -> py::object {
            const int h = env.env().decision_horizon();
            if (h == 0) return py::none();
            return py::int_(h);
          },
          "control steps per decision (None for moi: the chosen level's)")
      .def_property_readonly("control_dt",
                             [](VectorEnv& env) { return env.humanoid().config().control_dt(); })
      .def_property_readonly(
          "max_episode_steps",
          [](VectorEnv& env) { return env.humanoid().config().max_episode_steps; })
      .def_property_readonly(
          "qpos",
          [](py::object self) {
            VectorEnv& env = self.cast<VectorEnv&>();
            const auto& state = env.humanoid().state();
            return state_view(env, state.qpos.data(), state.nq, self);
          },
          "read-only view [num_envs, nq] of the generalized positions (engine/model.hpp's layout)")
      .def_property_readonly(
          "qvel",
          [](py::object self) {
            VectorEnv& env = self.cast<VectorEnv&>();
            const auto& state = env.humanoid().state();
            return state_view(env, state.qvel.data(), state.nv, self);
          },
          "read-only view [num_envs, nv] of the generalized velocities")
      .def_property_readonly(
          "last_actions_address", [](VectorEnv& env) { return env.last_actions; },
          "address the last step() read its actions from (the zero-copy check of the tests)")
      .def("__repr__", [](VectorEnv& env) {
        return "VectorEnv(task='" + env.env().task() + "', interface='" + env.env().interface() +
               "', num_envs=" + std::to_string(env.num_envs()) +
               ", obs_dim=" + std::to_string(env.obs_dim()) +
               ", action_dim=" + std::to_string(env.action_dim()) + ")";
      });
}

}  // namespace mpyr::python
