// The pyramid at run time (paper, "Recursive Temporal Interfaces"): for a chosen top level T it
// holds every env's active latents z_T .. z_1, its step within the current top block and the block
// boundaries (envs drift out of phase after resets; every level refreshes when an episode starts),
// and per control step runs nn::LevelPass once: D_T over the envs at a level-(T-1) boundary, ...,
// D_2 over the envs at a z1 boundary (every env: H_1 = 1), D_1 over every env, each one batched
// GEMM chain over exactly those rows. Distillation, evaluation, probes and downstream training all
// decode through it. The caller supplies z_T at the top boundaries (an encoder mean, a prior
// sample, a policy's decision).
// Mixture of Interfaces: at its boundary an env may instead start an option at a lower level g
// (set_option_level): its block then covers H_g steps, the caller supplies z_g, and only D_g ..
// D_1 run for it; the pass stays one per step over all envs, whatever their levels.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"
#include "nn/level_pass.hpp"
#include "nn/tensor.hpp"
#include "pyramid/pyramid_model.hpp"

namespace mpyr::pyramid {

class PyramidRuntime {
 public:
  // Levels 1..top of `model` (which must outlive the runtime), for num_envs envs. Every env
  // starts at a top boundary.
  PyramidRuntime(PyramidModel& model, int top_level, int num_envs);

  int top_level() const { return top_; }
  int num_envs() const { return num_envs_; }
  int top_horizon() const { return horizon_[static_cast<size_t>(top_)]; }

  // Envs with started[e] != 0 begin a new top block before the next step (episode starts).
  void begin_episodes(const uint8_t* started);
  // [num_envs]: envs at a top boundary before the next step: their top_latents() rows must be
  // written before step().
  std::span<const uint8_t> top_boundary() const { return top_boundary_; }
  // [num_envs, latent_dim(top)]: z_T of each env (held between its boundaries).
  float* top_latents() { return latents_[static_cast<size_t>(top_)].data(); }
  // Mixture of Interfaces: env (at a boundary) starts its next block at `level` (1 .. top) instead
  // of the top level; the level holds until its next boundary. Its z_level row of
  // latents_to_write(level) must be written before step(). Throws off a boundary.
  void set_option_level(int env, int level);
  int option_level(int env) const { return option_level_[static_cast<size_t>(env)]; }
  float* latents_to_write(int level) { return latents_[static_cast<size_t>(level)].data(); }

  // Residual Interfaces: residual [num_envs, latent_dim(level)] is added to z_level each time it
  // is decoded (level 1 .. top - 1), from the next step() on; null removes it. The caller owns it.
  void set_residual(int level, const float* residual);

  // One control step: proprio [num_envs, proprio_dim] raw s^p -> actions [num_envs, 69]; then each
  // env advances one step in its block.
  void step(const float* proprio, float* actions);

  // z_l as used in the last step() [num_envs, latent_dim(l)] (l = 1 .. top), for targets and
  // probes.
  const float* latents(int level) const { return latents_[static_cast<size_t>(level)].data(); }
  // Which envs each level's decoder ran for in the last step (level 1: every env).
  std::span<const int> decoded_envs(int level) const { return envs_[static_cast<size_t>(level)]; }
  // Control steps since env's block began (0 .. H - 1 of its option level), before the next step.
  int block_step(int env) const { return block_step_[static_cast<size_t>(env)]; }

  // Every env's block step and held latents, so that a resumed run unfolds exactly as an
  // uninterrupted one; load() throws nn::CheckpointError naming the tensor on another shape.
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix);

 private:
  PyramidModel& model_;
  int top_, num_envs_;
  std::vector<int> horizon_;                // [level] H_l, index 0 unused
  std::vector<nn::Tensor<float>> latents_;  // [level] z_l, index 0 unused
  std::vector<std::vector<int>> envs_;      // [level] envs whose D_l runs this step
  std::vector<std::vector<int>> phase_;     // [level] child index j of each env
  std::vector<int> block_step_;
  std::vector<int> option_level_;  // [env] the level its current block decodes from (top_ unless set)
  std::vector<uint8_t> top_boundary_;
  std::vector<nn::LevelRequest> requests_;
  std::vector<const float*> residual_;  // [level] added to z_level when decoded; index 0 unused
  nn::LevelPass pass_;
};

}  // namespace mpyr::pyramid
