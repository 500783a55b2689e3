// Mapping of Mlp / Adam / RunningNormalizer state to checkpoint tensors.
#include "nn/state_io.hpp"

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
}

void load_mlp(const Checkpoint& checkpoint, const std::string& prefix, Mlp<float>& mlp) {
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
