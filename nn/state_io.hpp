// Named-tensor layout of nn objects inside a Checkpoint: an MLP as <prefix>.w<l> [in, out] and
// <prefix>.b<l> [out] with <prefix>.activation [2] (hidden and output nn::Activation codes), so a
// checkpoint describes its own networks; Adam as <prefix>.m, <prefix>.v, <prefix>.step; a normaliser as
// <prefix>.mean, <prefix>.var, <prefix>.count (float64).
#pragma once

#include <string>

#include "nn/adam.hpp"
#include "nn/checkpoint.hpp"
#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"

namespace mpyr::nn {

void save_mlp(Checkpoint& checkpoint, const std::string& prefix, const Mlp<float>& mlp);
// Throws CheckpointError naming the tensor when a layer is missing or has another shape, or when
// the recorded activations differ from the network's.
void load_mlp(const Checkpoint& checkpoint, const std::string& prefix, Mlp<float>& mlp);
// The layer sizes and activations of the MLP saved under prefix, read from its weight shapes and
// <prefix>.activation (SiLU hidden, Identity output for checkpoints written before it existed).
// Throws CheckpointError naming the prefix when it holds no network or the shapes do not chain.
MlpConfig saved_mlp_config(const Checkpoint& checkpoint, const std::string& prefix);

void save_adam(Checkpoint& checkpoint, const std::string& prefix, const Adam<float>& adam);
void load_adam(const Checkpoint& checkpoint, const std::string& prefix, Adam<float>& adam);

void save_normalizer(Checkpoint& checkpoint, const std::string& prefix,
                     const RunningNormalizer& normalizer);
void load_normalizer(const Checkpoint& checkpoint, const std::string& prefix,
                     RunningNormalizer& normalizer);

}  // namespace mpyr::nn
