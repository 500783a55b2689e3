// The fused pyramid pass of one control step: for each level from the top down, gather the rows
// of the environments whose decoder runs this step, run that decoder as one batched GEMM chain
// over exactly those rows, and scatter its output (plus an optional residual) back, so D3's
// output feeds D2 and D2's feeds D1 within one call. Cost grows with the active rows only.
#pragma once

#include <span>
#include <vector>

#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"
#include "nn/tensor.hpp"

namespace mpyr::nn {

// One level's decoder. Its input row is [latent (latent_dim), proprio (proprio_dim, normalised
// if a normaliser is given), one-hot phase (phases, absent when 0)], in that order; the output
// width is network->output_size().
struct LevelDecoder {
  Mlp<float>* network = nullptr;
  int latent_dim = 0;
  int phases = 0;  // children per parent block (M_l = 5 for D2, 2 for D3); 0 for D1
  const RunningNormalizer* proprio_normalizer = nullptr;
};

// What one level does this step. Arrays are indexed by environment ([num_envs, width]); only
// the rows listed in `envs` are read or written.
struct LevelRequest {
  std::span<const int> envs;      // environments whose decoder runs now, in any order, no repeats
  const float* latent = nullptr;  // [num_envs, latent_dim]: usually the level above's `output`
  const int* phase = nullptr;     // [num_envs] child index in [0, phases); unused when phases = 0
  const float* residual =
      nullptr;              // [num_envs, output width], added to the decoded rows; may be null
  float* output = nullptr;  // [num_envs, output width]
};

class LevelPass {
 public:
  // decoders are ordered top level first (e.g. D3, D2, D1); every one sees the same proprio.
  LevelPass(std::vector<LevelDecoder> decoders, int proprio_dim);

  // Sizes gather/scatter buffers and the decoders' workspaces for up to max_envs active rows.
  void reserve(int max_envs);
  // proprio: [num_envs, proprio_dim]. requests[i] drives decoders[i]; they run in order, so a
  // level whose latent is the previous level's output sees this step's values.
  void run(const float* proprio, std::span<const LevelRequest> requests);

  int num_levels() const { return static_cast<int>(decoders_.size()); }
  int input_width(int level) const;

 private:
  std::vector<LevelDecoder> decoders_;
  int proprio_dim_;
  std::vector<Tensor<float>> gathered_;  // per level, [active rows, input width]
  int capacity_ = 0;
};

}  // namespace mpyr::nn
