// motionpyramid.Pyramid, PyramidLevel and PyramidRuntime: a committed pyramid's levels, each one's
// prior, encoder and decoder run on NumPy float32 batches, and the fused runtime that unfolds
// per-env latents through D_T .. D_1 into z0 actions (pyramid/pyramid_runtime.hpp). Inputs are raw
// (unnormalised) s^p and goals, as the envs' observations hold them; every network call normalises
// them with the level's own statistics, as the interfaces and controllers do.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <numeric>

#include "apps/pyramid_setup.hpp"
#include "nn/level_pass.hpp"
#include "pyramid/pyramid_model.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "python/bindings.hpp"
#include "python/numpy_views.hpp"

namespace mpyr::python {
namespace {

using Model = std::shared_ptr<pyramid::PyramidModel>;

void check_level(const pyramid::PyramidModel& model, int level, int top, const char* what) {
  if (level < 1 || level > top)
    throw py::value_error(std::string(what) + ": level expects 1 .. " + std::to_string(top) +
                          " (the pyramid has " + std::to_string(model.num_levels()) +
                          " level(s)), got " + std::to_string(level));
}

// A new float32 array [rows, cols].
py::array_t<float> rows_of(py::ssize_t rows, py::ssize_t cols) {
  return py::array_t<float>({rows, cols});
}

const float* floats(const py::array& a) { return static_cast<const float*>(a.data()); }

struct Level {
  Model model;
  int index;

  pyramid::LatentLevel& get() const { return model->level(index); }
  const pyramid::LevelSpec& spec() const { return get().spec(); }
  std::string name(const char* call) const {
    return "PyramidLevel(" + std::to_string(index) + ")." + call;
  }

  // A Gaussian head [rows, 2 latent] -> (mean, log_std), as the interfaces split it.
  py::tuple split(const float* heads, py::ssize_t rows) const {
    py::array_t<float> mean = rows_of(rows, spec().latent_dim);
    py::array_t<float> log_std = rows_of(rows, spec().latent_dim);
    pyramid::split_gaussian_head(spec(), heads, static_cast<int>(rows), mean.mutable_data(),
                                 log_std.mutable_data());
    return py::make_tuple(mean, log_std);
  }

  // p_l(z | s^p): proprio [B, proprio_dim] -> (mean, log_std) [B, latent_dim] each.
  py::tuple prior(py::handle proprio_in) const {
    const py::array proprio = float_rows(proprio_in, name("prior") + ": proprio", -1,
                                         spec().proprio_dim, Layout::CopyIfNeeded);
    const py::ssize_t rows = proprio.shape(0);
    nn::Tensor<float> inputs(rows, spec().proprio_dim);
    get().proprio_normalizer().normalize(floats(proprio), inputs.data(), static_cast<int>(rows));
    return split(get().prior().infer(inputs.data(), static_cast<int>(rows)), rows);
  }

  // q_l(z | s^p, goal): proprio [B, proprio_dim], goal [B, goal_dim] -> (mean, log_std).
  py::tuple encoder(py::handle proprio_in, py::handle goal_in) const {
    const pyramid::LevelSpec& s = spec();
    const py::array proprio = float_rows(proprio_in, name("encoder") + ": proprio", -1,
                                         s.proprio_dim, Layout::CopyIfNeeded);
    const py::ssize_t rows = proprio.shape(0);
    const py::array goal =
        float_rows(goal_in, name("encoder") + ": goal", rows, s.goal_dim, Layout::CopyIfNeeded);
    nn::Tensor<float> inputs(rows, s.encoder_input());
    for (py::ssize_t r = 0; r < rows; ++r) {
      std::memcpy(inputs.row(r), floats(proprio) + r * s.proprio_dim,
                  sizeof(float) * s.proprio_dim);
      std::memcpy(inputs.row(r) + s.proprio_dim, floats(goal) + r * s.goal_dim,
                  sizeof(float) * s.goal_dim);
    }
    get().normalizer().normalize(inputs.data(), inputs.data(), static_cast<int>(rows));
    return split(get().encoder().infer(inputs.data(), static_cast<int>(rows)), rows);
  }

  // D_l(z, s^p[, phase]) through nn::LevelPass with this level alone, as the fused pass runs it:
  // latent [B, latent_dim], proprio [B, proprio_dim], phase [B] in [0, phases) for l > 1 ->
  // [B, output_dim] (z0 actions for level 1, a child latent above).
  py::array decoder(py::handle latent_in, py::handle proprio_in, py::object phase_in) const {
    const pyramid::LevelSpec& s = spec();
    const py::array latent =
        float_rows(latent_in, name("decoder") + ": latent", -1, s.latent_dim, Layout::CopyIfNeeded);
    const py::ssize_t rows = latent.shape(0);
    const py::array proprio = float_rows(proprio_in, name("decoder") + ": proprio", rows,
                                         s.proprio_dim, Layout::CopyIfNeeded);
    std::vector<int> phase(static_cast<size_t>(rows), 0);
    if (s.phases > 0) {
      if (phase_in.is_none())
        throw py::type_error(name("decoder") + ": level " + std::to_string(index) + " has " +
                             std::to_string(s.phases) + " phases; give phase [B] in [0, " +
                             std::to_string(s.phases) + ")");
      const std::vector<int64_t> given = int_vector(phase_in, name("decoder") + ": phase", rows);
      for (py::ssize_t r = 0; r < rows; ++r) {
        const int64_t j = given[static_cast<size_t>(r)];
        if (j < 0 || j >= s.phases)
          throw py::value_error(name("decoder") + ": phase expects values in [0, " +
                                std::to_string(s.phases) + "), got " + std::to_string(j) +
                                " in row " + std::to_string(r));
        phase[static_cast<size_t>(r)] = static_cast<int>(j);
      }
    } else if (!phase_in.is_none()) {
      throw py::value_error(name("decoder") + ": level 1 takes no phase");
    }
    pyramid::LatentLevel& level = get();
    nn::LevelPass pass({{&level.decoder(), s.latent_dim, s.phases, &level.proprio_normalizer()}},
                       s.proprio_dim);
    pass.reserve(static_cast<int>(rows));
    std::vector<int> envs(static_cast<size_t>(rows));
    std::iota(envs.begin(), envs.end(), 0);
    py::array_t<float> out = rows_of(rows, s.output_dim);
    const nn::LevelRequest request{envs, floats(latent), phase.data(), nullptr, out.mutable_data()};
    pass.run(floats(proprio), std::span<const nn::LevelRequest>(&request, 1));
    return out;
  }

  // One network's layers as (weight [in, out], bias [out]) copies.
  py::list parameters(const std::string& network) const {
    pyramid::LatentLevel& level = get();
    const nn::Mlp<float>* mlp = network == "encoder"   ? &level.encoder()
                                : network == "prior"   ? &level.prior()
                                : network == "decoder" ? &level.decoder()
                                                       : nullptr;
    if (mlp == nullptr)
      throw py::value_error(name("parameters") + ": network expects encoder|prior|decoder, got '" +
                            network + "'");
    py::list layers;
    for (int l = 0; l < mlp->num_layers(); ++l) {
      py::array_t<float> weight = rows_of(mlp->layer_in(l), mlp->layer_out(l));
      py::array_t<float> bias(mlp->layer_out(l));
      std::memcpy(weight.mutable_data(), mlp->weight(l), sizeof(float) * weight.size());
      std::memcpy(bias.mutable_data(), mlp->bias(l), sizeof(float) * bias.size());
      layers.append(py::make_tuple(weight, bias));
    }
    return layers;
  }

  // The encoder input's normaliser: mean and population variance (float64 copies), eps, clip.
  py::dict normalizer() const {
    const nn::RunningNormalizer& n = get().normalizer();
    const std::vector<double> variance = n.variance();
    py::dict out;
    out["mean"] = py::array_t<double>(n.dim(), n.mean().data());
    out["variance"] = py::array_t<double>(n.dim(), variance.data());
    out["epsilon"] = n.epsilon();
    out["clip"] = n.clip();
    out["count"] = n.count();
    return out;
  }
};

// PyramidRuntime with the actions buffer its step() writes.
struct Runtime {
  Model model;  // outlives runtime (which refers to it)
  pyramid::PyramidRuntime runtime;
  nn::Tensor<float> actions;

  Runtime(Model m, int top, int num_envs)
      : model(std::move(m)),
        runtime(*model, top, num_envs),
        actions(num_envs, model->level(1).spec().output_dim) {}
  int proprio_dim() const { return model->level(1).spec().proprio_dim; }
  int latent_dim(int level) const { return model->level(level).spec().latent_dim; }
};

constexpr const char* kPyramidDoc = R"(A committed pyramid (docs/python.md).

Pyramid(path=None): an exported pyramid directory (pyramid.ckpt), a run directory
(checkpoint.ckpt) or a checkpoint file; None: assets/models/pyramid. level(l) gives level l's
networks (1-based, as in the paper), runtime(top_level, num_envs) the fused runtime.)";

constexpr const char* kRuntimeDoc = R"(The fused pyramid runtime (pyramid/pyramid_runtime.hpp).

Per control step: write z_T into top_latents for the envs whose top_boundary is True, then
step(proprio) runs D_T .. D_1 once over the envs each decoder is due for and returns the z0
actions [num_envs, 69] (a read-only view, overwritten by the next step).)";

}  // namespace

void bind_pyramid(py::module_& m) {
  py::class_<Level>(m, "PyramidLevel", "One pyramid level: its prior, encoder and decoder")
      .def_property_readonly("level", [](const Level& l) { return l.index; })
      .def_property_readonly(
          "horizon", [](const Level& l) { return l.spec().horizon; },
          "H_l: control steps one decision covers")
      .def_property_readonly(
          "phases", [](const Level& l) { return l.spec().phases; },
          "M_l: child blocks per block (0 for level 1)")
      .def_property_readonly("latent_dim", [](const Level& l) { return l.spec().latent_dim; })
      .def_property_readonly("output_dim", [](const Level& l) { return l.spec().output_dim; })
      .def_property_readonly("proprio_dim", [](const Level& l) { return l.spec().proprio_dim; })
      .def_property_readonly("goal_dim", [](const Level& l) { return l.spec().goal_dim; })
      .def_property_readonly("goal_offsets", [](const Level& l) { return l.spec().goal_offsets; })
      .def_property_readonly(
          "logvar_range",
          [](const Level& l) { return py::make_tuple(l.spec().logvar_min, l.spec().logvar_max); })
      .def("prior", &Level::prior, py::arg("proprio"),
           "p_l(z | s^p): proprio float32 [B, proprio_dim] -> (mean, log_std) [B, latent_dim]")
      .def("encoder", &Level::encoder, py::arg("proprio"), py::arg("goal"),
           "q_l(z | s^p, goal): proprio [B, proprio_dim], goal [B, goal_dim] -> (mean, log_std)")
      .def("decoder", &Level::decoder, py::arg("latent"), py::arg("proprio"),
           py::arg("phase") = py::none(),
           "D_l: latent [B, latent_dim], proprio [B, proprio_dim], phase [B] (levels > 1) -> "
           "[B, output_dim]")
      .def("parameters", &Level::parameters, py::arg("network"),
           "encoder|prior|decoder layers as [(weight [in, out], bias [out]), ...] (copies; "
           "hidden layers SiLU, the last linear)")
      .def("normalizer", &Level::normalizer,
           "the encoder input's statistics (the prior and decoder use the first proprio_dim)")
      .def("__repr__", [](const Level& l) {
        const pyramid::LevelSpec& s = l.spec();
        return "PyramidLevel(level=" + std::to_string(s.level) +
               ", horizon=" + std::to_string(s.horizon) +
               ", latent_dim=" + std::to_string(s.latent_dim) +
               ", output_dim=" + std::to_string(s.output_dim) + ")";
      });

  py::class_<Runtime>(m, "PyramidRuntime", kRuntimeDoc)
      .def_property_readonly("top_level", [](const Runtime& r) { return r.runtime.top_level(); })
      .def_property_readonly("num_envs", [](const Runtime& r) { return r.runtime.num_envs(); })
      .def_property_readonly("top_horizon",
                             [](const Runtime& r) { return r.runtime.top_horizon(); })
      .def_property_readonly(
          "top_boundary",
          [](py::object self) {
            Runtime& r = self.cast<Runtime&>();
            return bool_view(r.runtime.top_boundary().data(), {r.runtime.num_envs()}, self);
          },
          "bool [num_envs] (read-only view): envs whose z_T must be written before step()")
      .def_property_readonly(
          "top_latents",
          [](py::object self) {
            Runtime& r = self.cast<Runtime&>();
            const int top = r.runtime.top_level();
            return float_view(r.runtime.top_latents(), {r.runtime.num_envs(), r.latent_dim(top)},
                              self, true);
          },
          "float32 [num_envs, latent_dim(T)], writable view: each env's z_T, held between its "
          "boundaries")
      .def(
          "latents",
          [](py::object self, int level) {
            Runtime& r = self.cast<Runtime&>();
            check_level(*r.model, level, r.runtime.top_level(), "PyramidRuntime.latents");
            return float_view(r.runtime.latents(level), {r.runtime.num_envs(), r.latent_dim(level)},
                              self);
          },
          py::arg("level"), "z_level as used in the last step (read-only view)")
      .def(
          "decoded_envs",
          [](const Runtime& r, int level) {
            check_level(*r.model, level, r.runtime.top_level(), "PyramidRuntime.decoded_envs");
            const auto envs = r.runtime.decoded_envs(level);
            return py::array_t<int>(static_cast<py::ssize_t>(envs.size()), envs.data());
          },
          py::arg("level"), "the envs D_level ran for in the last step (a copy)")
      .def(
          "block_steps",
          [](const Runtime& r) {
            py::array_t<int> steps(r.runtime.num_envs());
            for (int e = 0; e < r.runtime.num_envs(); ++e)
              steps.mutable_data()[e] = r.runtime.block_step(e);
            return steps;
          },
          "each env's control steps into its block (a copy)")
      .def(
          "begin_episodes",
          [](Runtime& r, py::handle started) {
            const std::vector<int64_t> given =
                int_vector(started, "PyramidRuntime.begin_episodes: started", r.runtime.num_envs());
            std::vector<uint8_t> flags(given.size());
            for (size_t e = 0; e < given.size(); ++e) flags[e] = given[e] != 0;
            r.runtime.begin_episodes(flags.data());
          },
          py::arg("started"), "envs with started[e] begin a new top block before the next step")
      .def(
          "set_option_level",
          [](Runtime& r, int env, int level) { r.runtime.set_option_level(env, level); },
          py::arg("env"), py::arg("level"),
          "Mixture of Interfaces: env (at a boundary) starts its next block at level")
      .def(
          "step",
          [](py::object self, py::handle proprio_in) {
            Runtime& r = self.cast<Runtime&>();
            const py::array proprio =
                float_rows(proprio_in, "PyramidRuntime.step: proprio", r.runtime.num_envs(),
                           r.proprio_dim(), Layout::CopyIfNeeded);
            r.runtime.step(floats(proprio), r.actions.data());
            return float_view(r.actions.data(), {r.runtime.num_envs(), r.actions.cols()}, self);
          },
          py::arg("proprio"),
          "one control step: raw s^p float32 [num_envs, proprio_dim] -> z0 actions [num_envs, "
          "69] (read-only view)");

  py::class_<pyramid::PyramidModel, Model>(m, "Pyramid", kPyramidDoc)
      .def(py::init([](std::optional<std::string> path) {
             const std::string file =
                 apps::pyramid_checkpoint_path(path ? *path : apps::default_pyramid_path());
             return std::make_shared<pyramid::PyramidModel>(pyramid::PyramidModel::load(file));
           }),
           py::arg("path") = py::none())
      .def_property_readonly("num_levels", [](const Model& p) { return p->num_levels(); })
      .def("__len__", [](const Model& p) { return p->num_levels(); })
      .def(
          "level",
          [](const Model& p, int level) {
            check_level(*p, level, p->num_levels(), "Pyramid.level");
            return Level{p, level};
          },
          py::arg("level"))
      .def(
          "runtime",
          [](const Model& p, int top_level, int num_envs) {
            check_level(*p, top_level, p->num_levels(), "Pyramid.runtime");
            if (num_envs < 1)
              throw py::value_error("Pyramid.runtime: num_envs expects an integer >= 1, got " +
                                    std::to_string(num_envs));
            return std::make_unique<Runtime>(p, top_level, num_envs);
          },
          py::arg("top_level"), py::arg("num_envs"));
}

}  // namespace mpyr::python
