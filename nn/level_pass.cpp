// Gather -> MLP forward -> scatter for each pyramid level in turn.
#include "nn/level_pass.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mpyr::nn {

LevelPass::LevelPass(std::vector<LevelDecoder> decoders, int proprio_dim)
    : decoders_(std::move(decoders)), proprio_dim_(proprio_dim), gathered_(decoders_.size()) {
  for (size_t level = 0; level < decoders_.size(); ++level) {
    const LevelDecoder& decoder = decoders_[level];
    if (decoder.network == nullptr)
      throw std::invalid_argument("LevelPass: decoder " + std::to_string(level) +
                                  " has no network");
    if (decoder.network->input_size() != input_width(static_cast<int>(level)))
      throw std::invalid_argument("LevelPass: decoder " + std::to_string(level) + " takes " +
                                  std::to_string(decoder.network->input_size()) +
                                  " inputs, but latent " + std::to_string(decoder.latent_dim) +
                                  " + proprio " + std::to_string(proprio_dim) + " + phases " +
                                  std::to_string(decoder.phases) + " = " +
                                  std::to_string(input_width(static_cast<int>(level))));
    if (decoder.proprio_normalizer != nullptr && decoder.proprio_normalizer->dim() != proprio_dim)
      throw std::invalid_argument("LevelPass: decoder " + std::to_string(level) +
                                  "'s normaliser has dim " +
                                  std::to_string(decoder.proprio_normalizer->dim()) +
                                  ", expected proprio_dim " + std::to_string(proprio_dim));
  }
}

int LevelPass::input_width(int level) const {
  const LevelDecoder& decoder = decoders_[static_cast<size_t>(level)];
  return decoder.latent_dim + proprio_dim_ + decoder.phases;
}

void LevelPass::reserve(int max_envs) {
  if (max_envs <= capacity_) return;
  capacity_ = max_envs;
  for (size_t level = 0; level < decoders_.size(); ++level) {
    gathered_[level].resize(max_envs, input_width(static_cast<int>(level)));
    decoders_[level].network->reserve(max_envs);
  }
}

void LevelPass::run(const float* proprio, std::span<const LevelRequest> requests) {
  if (requests.size() != decoders_.size())
    throw std::invalid_argument("LevelPass::run: " + std::to_string(requests.size()) +
                                " requests for " + std::to_string(decoders_.size()) + " levels");
  for (size_t level = 0; level < decoders_.size(); ++level) {
    const LevelDecoder& decoder = decoders_[level];
    const LevelRequest& request = requests[level];
    const int rows = static_cast<int>(request.envs.size());
    if (rows == 0) continue;  // no decoder work at all for an idle level
    const int width = input_width(static_cast<int>(level));
    const int out_width = decoder.network->output_size();
    // Checked before any work so a bad phase leaves every output untouched.
    for (int row = 0; row < rows && decoder.phases > 0; ++row) {
      const int phase = request.phase[request.envs[static_cast<size_t>(row)]];
      if (phase < 0 || phase >= decoder.phases)
        throw std::out_of_range("LevelPass::run: level " + std::to_string(level) + " env " +
                                std::to_string(request.envs[static_cast<size_t>(row)]) +
                                " has phase " + std::to_string(phase) + ", expected [0, " +
                                std::to_string(decoder.phases) + ")");
    }

    Tensor<float>& gathered = gathered_[level];
    if (rows > capacity_) reserve(rows);
    gathered.resize(rows, width);

#pragma omp parallel for schedule(static) if (rows > 256)
    for (int row = 0; row < rows; ++row) {
      const int64_t env = request.envs[static_cast<size_t>(row)];
      float* destination = gathered.row(row);
      std::copy_n(request.latent + env * decoder.latent_dim, decoder.latent_dim, destination);
      float* proprio_slot = destination + decoder.latent_dim;
      if (decoder.proprio_normalizer != nullptr)
        decoder.proprio_normalizer->normalize(proprio + env * proprio_dim_, proprio_slot, 1);
      else
        std::copy_n(proprio + env * proprio_dim_, proprio_dim_, proprio_slot);
      if (decoder.phases > 0) {
        float* phase_slot = proprio_slot + proprio_dim_;
        std::fill_n(phase_slot, decoder.phases, 0.0f);
        phase_slot[request.phase[env]] = 1.0f;
      }
    }
    const float* decoded = decoder.network->infer(gathered.data(), rows);

#pragma omp parallel for schedule(static) if (rows > 256)
    for (int row = 0; row < rows; ++row) {
      const int64_t env = request.envs[static_cast<size_t>(row)];
      const float* source = decoded + static_cast<int64_t>(row) * out_width;
      float* destination = request.output + env * out_width;
      if (request.residual != nullptr) {
        const float* residual = request.residual + env * out_width;
        for (int c = 0; c < out_width; ++c) destination[c] = source[c] + residual[c];
      } else {
        std::copy_n(source, out_width, destination);
      }
    }
  }
}

}  // namespace mpyr::nn
