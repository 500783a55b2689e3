// PyramidRuntime: block bookkeeping and the fused pass of one control step.
#include "pyramid/pyramid_runtime.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mpyr::pyramid {
namespace {

std::vector<nn::LevelDecoder> decoders(PyramidModel& model, int top) {
  if (top < 1 || top > model.num_levels())
    throw std::invalid_argument("PyramidRuntime: top level " + std::to_string(top) +
                                " of a pyramid with " + std::to_string(model.num_levels()) +
                                " level(s)");
  std::vector<nn::LevelDecoder> out;
  for (int l = top; l >= 1; --l) {
    LatentLevel& level = model.level(l);
    out.push_back({&level.decoder(), level.spec().latent_dim, level.spec().phases,
                   &level.proprio_normalizer()});
  }
  return out;
}

}  // namespace

PyramidRuntime::PyramidRuntime(PyramidModel& model, int top_level, int num_envs)
    : model_(model),
      top_(top_level),
      num_envs_(num_envs),
      pass_(decoders(model, top_level), model.level(1).spec().proprio_dim) {
  horizon_.assign(static_cast<size_t>(top_ + 1), 1);
  latents_.resize(static_cast<size_t>(top_ + 1));
  envs_.resize(static_cast<size_t>(top_ + 1));
  phase_.resize(static_cast<size_t>(top_ + 1));
  for (int l = 1; l <= top_; ++l) {
    const LevelSpec& spec = model_.level(l).spec();
    horizon_[static_cast<size_t>(l)] = spec.horizon;
    if (l > 1 && spec.output_dim != model_.level(l - 1).spec().latent_dim)
      throw std::invalid_argument("PyramidRuntime: level " + std::to_string(l) + " emits " +
                                  std::to_string(spec.output_dim) + " values, level " +
                                  std::to_string(l - 1) + " takes latents of " +
                                  std::to_string(model_.level(l - 1).spec().latent_dim));
    if (l > 1 && spec.horizon != spec.phases * horizon_[static_cast<size_t>(l - 1)])
      throw std::invalid_argument("PyramidRuntime: level " + std::to_string(l) + " covers " +
                                  std::to_string(spec.horizon) + " steps with " +
                                  std::to_string(spec.phases) + " children of " +
                                  std::to_string(horizon_[static_cast<size_t>(l - 1)]));
    latents_[static_cast<size_t>(l)] = nn::Tensor<float>(num_envs, spec.latent_dim);
    envs_[static_cast<size_t>(l)].reserve(static_cast<size_t>(num_envs));
    phase_[static_cast<size_t>(l)].assign(static_cast<size_t>(num_envs), 0);
  }
  block_step_.assign(static_cast<size_t>(num_envs), 0);
  option_level_.assign(static_cast<size_t>(num_envs), top_);
  top_boundary_.assign(static_cast<size_t>(num_envs), 1);
  residual_.assign(static_cast<size_t>(top_ + 1), nullptr);
  pass_.reserve(num_envs);
}

void PyramidRuntime::set_residual(int level, const float* residual) {
  if (level < 1 || level >= top_)
    throw std::invalid_argument("PyramidRuntime: a residual on z" + std::to_string(level) +
                                " of a runtime decoding from z" + std::to_string(top_) +
                                " (levels 1 .. " + std::to_string(top_ - 1) + " are decoded)");
  residual_[static_cast<size_t>(level)] = residual;
}

void PyramidRuntime::set_option_level(int env, int level) {
  if (env < 0 || env >= num_envs_ || level < 1 || level > top_)
    throw std::invalid_argument("PyramidRuntime::set_option_level: env " + std::to_string(env) +
                                " level " + std::to_string(level) + " (envs 0 .. " +
                                std::to_string(num_envs_ - 1) + ", levels 1 .. " +
                                std::to_string(top_) + ")");
  if (!top_boundary_[static_cast<size_t>(env)])
    throw std::logic_error("PyramidRuntime::set_option_level: env " + std::to_string(env) +
                           " is inside a block (step " +
                           std::to_string(block_step_[static_cast<size_t>(env)]) + ")");
  option_level_[static_cast<size_t>(env)] = level;
}

void PyramidRuntime::begin_episodes(const uint8_t* started) {
  for (int e = 0; e < num_envs_; ++e)
    if (started[e]) {
      block_step_[static_cast<size_t>(e)] = 0;
      top_boundary_[static_cast<size_t>(e)] = 1;
    }
}

void PyramidRuntime::step(const float* proprio, float* actions) {
  // which decoders run: D_l for the envs at a child boundary of level l, with child index j
  for (int l = 2; l <= top_; ++l) {
    const int h = horizon_[static_cast<size_t>(l)], child = horizon_[static_cast<size_t>(l - 1)];
    std::vector<int>& envs = envs_[static_cast<size_t>(l)];
    std::vector<int>& phase = phase_[static_cast<size_t>(l)];
    envs.clear();
    for (int e = 0; e < num_envs_; ++e) {
      if (option_level_[static_cast<size_t>(e)] < l) continue;  // its block starts below D_l
      const int in_block = block_step_[static_cast<size_t>(e)] % h;
      if (in_block % child != 0) continue;
      envs.push_back(e);
      phase[static_cast<size_t>(e)] = in_block / child;
    }
  }
  std::vector<int>& all = envs_[1];
  if (static_cast<int>(all.size()) != num_envs_) {
    all.resize(static_cast<size_t>(num_envs_));
    for (int e = 0; e < num_envs_; ++e) all[static_cast<size_t>(e)] = e;
  }
  requests_.clear();
  for (int l = top_; l >= 1; --l) {
    float* out = l == 1 ? actions : latents_[static_cast<size_t>(l - 1)].data();
    requests_.push_back({envs_[static_cast<size_t>(l)], latents_[static_cast<size_t>(l)].data(),
                         phase_[static_cast<size_t>(l)].data(),
                         l == 1 ? nullptr : residual_[static_cast<size_t>(l - 1)], out});
  }
  pass_.run(proprio, requests_);
  for (int e = 0; e < num_envs_; ++e) {
    int& k = block_step_[static_cast<size_t>(e)];
    k = (k + 1) % horizon_[static_cast<size_t>(option_level_[static_cast<size_t>(e)])];
    top_boundary_[static_cast<size_t>(e)] = k == 0;
  }
}

void PyramidRuntime::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  const int64_t n = num_envs_;
  const std::vector<double> steps(block_step_.begin(), block_step_.end());
  const std::vector<double> boundary(top_boundary_.begin(), top_boundary_.end());
  checkpoint.put(prefix + ".block_step", {n}, std::span<const double>(steps));
  checkpoint.put(prefix + ".top_boundary", {n}, std::span<const double>(boundary));
  const std::vector<double> levels(option_level_.begin(), option_level_.end());
  checkpoint.put(prefix + ".option_level", {n}, std::span<const double>(levels));
  for (int l = 1; l <= top_; ++l) {
    const nn::Tensor<float>& z = latents_[static_cast<size_t>(l)];
    checkpoint.put(prefix + ".z" + std::to_string(l), {n, z.cols()},
                   std::span<const float>(z.data(), static_cast<size_t>(z.size())));
  }
}

void PyramidRuntime::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  const int64_t n = num_envs_;
  std::vector<double> values(static_cast<size_t>(n));
  checkpoint.get(prefix + ".block_step", {n}, std::span<double>(values));
  block_step_.assign(values.begin(), values.end());
  checkpoint.get(prefix + ".top_boundary", {n}, std::span<double>(values));
  top_boundary_.assign(values.begin(), values.end());
  option_level_.assign(static_cast<size_t>(n), top_);  // runtimes saved before MoI: every block at the top
  if (checkpoint.contains(prefix + ".option_level")) {
    checkpoint.get(prefix + ".option_level", {n}, std::span<double>(values));
    option_level_.assign(values.begin(), values.end());
  }
  for (int l = 1; l <= top_; ++l) {
    nn::Tensor<float>& z = latents_[static_cast<size_t>(l)];
    checkpoint.get(prefix + ".z" + std::to_string(l), {n, z.cols()},
                   std::span<float>(z.data(), static_cast<size_t>(z.size())));
  }
}

}  // namespace mpyr::pyramid
