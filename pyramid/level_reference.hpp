// Reference batches of the exported networks (pyramid/level_export.hpp): random raw inputs and
// the outputs of the C++ code that runs the level, so an export can be checked against ours by
// anyone who loads it. The code paths are the runtime's: the encoder and prior normalise, run
// Mlp::infer and split_gaussian_head as LevelController and prior_mean_plus_residual do; the
// decoder runs through nn::LevelPass as PyramidRuntime does.
// Inputs, from counter-based streams keyed by (seed, level, network): observation columns
// mean + sqrt(var + eps) t with t standard normal (the statistics the level was trained on),
// except one column of each row beyond the normaliser's clip (|t| 1.1 to 2.1 times it); latents
// standard normal; phases uniform in [0, M_l).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pyramid/latent_level.hpp"
#include "pyramid/level_export.hpp"

namespace mpyr::pyramid {

// One array of a reference batch: [rows, width] (width 0: [rows]), float32 or int64 values.
struct ReferenceArray {
  std::string port;  // the NetworkPort's name
  std::vector<int64_t> shape;
  std::vector<float> floats;
  std::vector<int64_t> integers;  // the phase
};

// Every input, then every output, of network_signature(level, kind), for `rows` rows.
std::vector<ReferenceArray> reference_batch(LatentLevel& level, LevelNetwork kind, int rows,
                                            uint64_t seed);

}  // namespace mpyr::pyramid
