// Mapping of Mlp / Adam / RunningNormalizer state to checkpoint tensors.
#include "nn/state_io.hpp"

#include <tuple>
#include <utility>
#include <vector>

namespace mpyr::nn {

void save_mlp(Checkpoint& checkpoint, const std::string& prefix, const Mlp<float>& mlp) {
  for (int layer = 0; layer < mlp.num_layers(); ++layer) {
    const int64_t in = mlp.layer_in(layer), out = mlp.layer_out(layer);
    checkpoint.put(prefix + ".w" + std::to_string(layer), {in, out},
                   std::span<const float>(mlp.weight(layer), static_cast<size_t>(in * out)));
    checkpoint.put(prefix + ".b" + std::to_string(layer), {out},
                   std::span<const float>(mlp.bias(layer), static_cast<size_t>(out)));
  }
  const double activation[2] = {static_cast<double>(mlp.config().hidden),
                                static_cast<double>(mlp.config().output)};
  checkpoint.put(prefix + ".activation", {2}, std::span<const double>(activation, 2));
}

namespace {
// Recorded activations of the MLP under prefix; defaults where none were recorded.
std::pair<Activation, Activation> saved_activations(const Checkpoint& checkpoint,
                                                    const std::string& prefix) {
  const std::string name = prefix + ".activation";
  if (!checkpoint.contains(name)) return {Activation::SiLU, Activation::Identity};
  double codes[2];
  checkpoint.get(name, {2}, std::span<double>(codes, 2));
  for (const double code : codes)
    if (!(code >= 0 && code <= static_cast<double>(Activation::Tanh)) || code != static_cast<int>(code))
      throw CheckpointError(checkpoint.source() + ": tensor " + name + ": unknown activation code " +
                            std::to_string(code));
  return {static_cast<Activation>(static_cast<int>(codes[0])),
          static_cast<Activation>(static_cast<int>(codes[1]))};
}
}  // namespace

MlpConfig saved_mlp_config(const Checkpoint& checkpoint, const std::string& prefix) {
  MlpConfig config;
  for (int layer = 0;; ++layer) {
    const std::string name = prefix + ".w" + std::to_string(layer);
    if (!checkpoint.contains(name)) break;
    const std::vector<int64_t>& shape = checkpoint.at(name).shape;
    if (shape.size() != 2)
      throw CheckpointError(checkpoint.source() + ": tensor " + name + ": expected [in, out], got " +
                            shape_string(shape));
    if (config.sizes.empty()) config.sizes.push_back(static_cast<int>(shape[0]));
    if (config.sizes.back() != shape[0])
      throw CheckpointError(checkpoint.source() + ": tensor " + name + ": input size " +
                            std::to_string(shape[0]) + " does not follow layer " +
                            std::to_string(layer - 1) + "'s output " + std::to_string(config.sizes.back()));
    config.sizes.push_back(static_cast<int>(shape[1]));
  }
  if (config.sizes.empty())
    throw CheckpointError(checkpoint.source() + ": no network under " + prefix + " (no " + prefix + ".w0)");
  std::tie(config.hidden, config.output) = saved_activations(checkpoint, prefix);
  return config;
}

void load_mlp(const Checkpoint& checkpoint, const std::string& prefix, Mlp<float>& mlp) {
  const auto [hidden, output] = saved_activations(checkpoint, prefix);
  if (hidden != mlp.config().hidden || output != mlp.config().output)
    throw CheckpointError(checkpoint.source() + ": tensor " + prefix + ".activation: saved " +
                          std::string(activation_name(hidden)) + "/" + std::string(activation_name(output)) +
                          ", the network expects " + std::string(activation_name(mlp.config().hidden)) + "/" +
                          std::string(activation_name(mlp.config().output)));
  for (int layer = 0; layer < mlp.num_layers(); ++layer) {
    const int64_t in = mlp.layer_in(layer), out = mlp.layer_out(layer);
    checkpoint.get(prefix + ".w" + std::to_string(layer), {in, out},
                   std::span<float>(mlp.weight(layer), static_cast<size_t>(in * out)));
    checkpoint.get(prefix + ".b" + std::to_string(layer), {out},
                   std::span<float>(mlp.bias(layer), static_cast<size_t>(out)));
  }
}

void save_adam(Checkpoint& checkpoint, const std::string& prefix, const Adam<float>& adam) {
  const int64_t count = static_cast<int64_t>(adam.first_moment().size());
  checkpoint.put(prefix + ".m", {count}, adam.first_moment());
  checkpoint.put(prefix + ".v", {count}, adam.second_moment());
  const double steps = static_cast<double>(adam.steps());
  checkpoint.put(prefix + ".step", {1}, std::span<const double>(&steps, 1));
}

void load_adam(const Checkpoint& checkpoint, const std::string& prefix, Adam<float>& adam) {
  const int64_t count = static_cast<int64_t>(adam.first_moment().size());
  checkpoint.get(prefix + ".m", {count}, adam.first_moment());
  checkpoint.get(prefix + ".v", {count}, adam.second_moment());
  double steps = 0;
  checkpoint.get(prefix + ".step", {1}, std::span<double>(&steps, 1));
  adam.set_steps(static_cast<int64_t>(steps));
}

void save_normalizer(Checkpoint& checkpoint, const std::string& prefix,
                     const RunningNormalizer& normalizer) {
  const int64_t dim = normalizer.dim();
  const std::vector<double> variance = normalizer.variance();
  const double count = normalizer.count();
  checkpoint.put(prefix + ".mean", {dim}, normalizer.mean());
  checkpoint.put(prefix + ".var", {dim}, std::span<const double>(variance));
  checkpoint.put(prefix + ".count", {1}, std::span<const double>(&count, 1));
}

void load_normalizer(const Checkpoint& checkpoint, const std::string& prefix,
                     RunningNormalizer& normalizer) {
  const int64_t dim = normalizer.dim();
  std::vector<double> mean(static_cast<size_t>(dim)), variance(static_cast<size_t>(dim));
  double count = 0;
  checkpoint.get(prefix + ".mean", {dim}, std::span<double>(mean));
  checkpoint.get(prefix + ".var", {dim}, std::span<double>(variance));
  checkpoint.get(prefix + ".count", {1}, std::span<double>(&count, 1));
  normalizer.set_state(count, mean, variance);
}

}  // namespace mpyr::nn
