// A level's three networks as self-contained exports (ONNX graphs and PyTorch state dicts,
// docs/export.md): each maps raw inputs to exactly what the C++ forward code computes.
//   encoder l:  (proprio [B, P], goal [B, G]) -> x = clip(([proprio, goal] - mean) / std, +-clip)
//               with the level's normaliser of all P + G columns; heads = MLP_q(x) [B, 2 d];
//               mean = heads[:, :d], log_std = 0.5 clamp(heads[:, d:], logvar_min, logvar_max)
//               (LevelController::choose_latents, split_gaussian_head)
//   prior l:    proprio [B, P] -> the same with the normaliser's first P columns and MLP_p
//   decoder l:  (latent [B, d], proprio [B, P][, phase int64 [B]]) -> MLP_D([latent,
//               clip((proprio - mean) / std), one_hot(phase, M_l)]) [B, output_dim], named
//               "action" at level 1 and "child_latent" above (nn::LevelPass); phase only where
//               the level has phases (M_l > 0); a phase outside [0, M_l) gives a zero one-hot in
//               ONNX where the C++ pass throws
// B is the batch (dynamic), P = spec.proprio_dim, G = spec.goal_dim, d = spec.latent_dim. The
// goal is assembled outside the network (rl/tracking_task.hpp future_reference_observations).
// Tensor names: "normalizer.scale|shift" and "mlp.layers.<l>.weight|bias" (nn/export_layers.hpp),
// the same in both formats.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "nn/mlp.hpp"
#include "nn/normalizer.hpp"
#include "nn/onnx_model.hpp"
#include "nn/torch_state_dict.hpp"
#include "pyramid/latent_level.hpp"

namespace mpyr::pyramid {

enum class LevelNetwork { Encoder, Prior, Decoder };
inline constexpr std::array<LevelNetwork, 3> kLevelNetworks = {
    LevelNetwork::Encoder, LevelNetwork::Prior, LevelNetwork::Decoder};

std::string_view network_kind_name(LevelNetwork kind);  // "encoder", "prior", "decoder"
// "level<l>_<kind>": the file stem of the network's exports and its key prefix in reference.npz.
std::string network_name(int level, LevelNetwork kind);

// One input or output of an exported network: [batch, width] float32, or [batch] int64 (the
// decoder's phase; width 0).
struct NetworkPort {
  std::string name;
  bool integer = false;
  int64_t width = 0;
  std::string doc;
};

struct NetworkSignature {
  std::string name;
  int level = 1;
  LevelNetwork kind = LevelNetwork::Encoder;
  std::vector<NetworkPort> inputs, outputs;
};

NetworkSignature network_signature(const LatentLevel& level, LevelNetwork kind);
const nn::Mlp<float>& network_mlp(const LatentLevel& level, LevelNetwork kind);
// The normaliser a network applies: all encoder columns for the encoder, s^p's for the others.
const nn::RunningNormalizer& network_normalizer(const LatentLevel& level, LevelNetwork kind);

// The network as an ONNX graph (opset 13 ops: Concat, Mul, Add, Clip, Gemm, Sigmoid, Relu, Elu,
// Tanh, Identity, Slice, Unsqueeze, Equal, Cast), inputs and outputs as network_signature says.
nn::OnnxGraph network_onnx_graph(const LatentLevel& level, LevelNetwork kind);
// Its parameters as a PyTorch state dict: the normaliser's scale and shift, the MLP's layers.
std::vector<nn::StateDictTensor> network_state_dict(const LatentLevel& level, LevelNetwork kind);

}  // namespace mpyr::pyramid
