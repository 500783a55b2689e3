// reference_batch: inputs drawn from the level's normaliser statistics, outputs from the runtime's
// forward code.
#include "pyramid/level_reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nn/level_pass.hpp"
#include "nn/random.hpp"
#include "nn/tensor.hpp"

namespace mpyr::pyramid {
namespace {

constexpr uint64_t kReferencePurpose = 0x52454642ull;  // "REFB"

// [rows, columns] raw observation columns [first, first + columns) of `normalizer`'s statistics:
// mean + sqrt(var + eps) t with t standard normal, except one column per row (drawn uniformly)
// where |t| is 1.1 to 2.1 times the clip, so every row meets the clip.
nn::Tensor<float> observation_rows(const nn::RunningNormalizer& normalizer, int first, int columns,
                                   int rows, nn::Random& random) {
  const std::vector<double> variance = normalizer.variance();
  nn::Tensor<float> out(rows, columns);
  for (int r = 0; r < rows; ++r) {
    const int clipped = std::min(columns - 1, static_cast<int>(random.uniform() * columns));
    for (int c = 0; c < columns; ++c) {
      const size_t column = static_cast<size_t>(first + c);
      const double sigma = std::sqrt(variance[column] + normalizer.epsilon());
      double t = random.normal();
      if (c == clipped) t = (t < 0 ? -1.0 : 1.0) * normalizer.clip() * (1.1 + random.uniform());
      out(r, c) = static_cast<float>(normalizer.mean()[column] + sigma * t);
    }
  }
  return out;
}

ReferenceArray float_array(const std::string& port, const float* values, int rows, int width) {
  ReferenceArray array{port, {rows, width}, {}, {}};
  array.floats.assign(values, values + static_cast<size_t>(rows) * static_cast<size_t>(width));
  return array;
}

ReferenceArray float_array(const std::string& port, const nn::Tensor<float>& tensor) {
  return float_array(port, tensor.data(), static_cast<int>(tensor.rows()),
                     static_cast<int>(tensor.cols()));
}

// mean and log_std of heads [rows, 2 d] (split_gaussian_head).
void append_gaussian(std::vector<ReferenceArray>& out, const LevelSpec& spec, const float* heads,
                     int rows) {
  nn::Tensor<float> mean(rows, spec.latent_dim), log_std(rows, spec.latent_dim);
  split_gaussian_head(spec, heads, rows, mean.data(), log_std.data());
  out.push_back(float_array("mean", mean));
  out.push_back(float_array("log_std", log_std));
}

}  // namespace

std::vector<ReferenceArray> reference_batch(LatentLevel& level, LevelNetwork kind, int rows,
                                            uint64_t seed) {
  if (rows <= 0) throw std::invalid_argument("reference_batch: rows must be positive");
  const LevelSpec& spec = level.spec();
  nn::Random random(seed, nn::stream_key(kReferencePurpose, static_cast<uint64_t>(spec.level),
                                         static_cast<uint64_t>(kind)));
  std::vector<ReferenceArray> out;
  switch (kind) {
    case LevelNetwork::Encoder: {
      const nn::Tensor<float> proprio =
          observation_rows(level.normalizer(), 0, spec.proprio_dim, rows, random);
      const nn::Tensor<float> goal =
          observation_rows(level.normalizer(), spec.proprio_dim, spec.goal_dim, rows, random);
      nn::Tensor<float> inputs(rows, spec.encoder_input());
      for (int r = 0; r < rows; ++r) {
        std::copy_n(proprio.row(r), spec.proprio_dim, inputs.row(r));
        std::copy_n(goal.row(r), spec.goal_dim, inputs.row(r) + spec.proprio_dim);
      }
      level.normalizer().normalize(inputs.data(), inputs.data(), rows);
      const float* heads = level.encoder().infer(inputs.data(), rows);
      out.push_back(float_array("proprio", proprio));
      out.push_back(float_array("goal", goal));
      append_gaussian(out, spec, heads, rows);
      break;
    }
    case LevelNetwork::Prior: {
      const nn::Tensor<float> proprio =
          observation_rows(level.proprio_normalizer(), 0, spec.proprio_dim, rows, random);
      nn::Tensor<float> inputs = proprio;
      level.proprio_normalizer().normalize(inputs.data(), inputs.data(), rows);
      const float* heads = level.prior().infer(inputs.data(), rows);
      out.push_back(float_array("proprio", proprio));
      append_gaussian(out, spec, heads, rows);
      break;
    }
    case LevelNetwork::Decoder: {
      nn::Tensor<float> latent(rows, spec.latent_dim);
      for (int64_t i = 0; i < latent.size(); ++i)
        latent.data()[i] = static_cast<float>(random.normal());
      const nn::Tensor<float> proprio =
          observation_rows(level.proprio_normalizer(), 0, spec.proprio_dim, rows, random);
      std::vector<int> phase(static_cast<size_t>(rows), 0), envs(static_cast<size_t>(rows));
      for (int r = 0; r < rows; ++r) {
        envs[static_cast<size_t>(r)] = r;
        if (spec.phases > 0)
          phase[static_cast<size_t>(r)] =
              std::min(spec.phases - 1, static_cast<int>(random.uniform() * spec.phases));
      }
      nn::LevelPass pass(
          {{&level.decoder(), spec.latent_dim, spec.phases, &level.proprio_normalizer()}},
          spec.proprio_dim);
      nn::Tensor<float> output(rows, spec.output_dim);
      const nn::LevelRequest request{envs, latent.data(), phase.data(), nullptr, output.data()};
      pass.run(proprio.data(), std::span<const nn::LevelRequest>(&request, 1));
      out.push_back(float_array("latent", latent));
      out.push_back(float_array("proprio", proprio));
      if (spec.phases > 0) {
        ReferenceArray array{"phase", {rows}, {}, {}};
        array.integers.assign(phase.begin(), phase.end());
        out.push_back(std::move(array));
      }
      out.push_back(float_array(network_signature(level, kind).outputs.at(0).name, output));
      break;
    }
  }
  return out;
}

}  // namespace mpyr::pyramid
