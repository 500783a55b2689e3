// Writes a small seeded three-level pyramid for the export-format test (tests/apps/
// export_formats_check.py): every activation the exports lower (identity, relu, silu, elu, tanh,
// in hidden and output positions), phases at levels 2 and 3, a multi-frame goal, a narrower
// log-variance clamp, and normaliser statistics with wide, offset and constant columns (the last
// normalise with scale 1 / sqrt(eps)).
// Usage: pyramid_export_sample_writer OUT.ckpt
#include <cstdio>
#include <exception>
#include <vector>

#include "nn/activation.hpp"
#include "nn/checkpoint.hpp"
#include "nn/random.hpp"
#include "pyramid/pyramid_model.hpp"

namespace {

using mpyr::nn::Activation;
using mpyr::pyramid::kReferenceColumns;
using mpyr::pyramid::LatentLevel;
using mpyr::pyramid::LevelSizes;
using mpyr::pyramid::LevelSpec;

constexpr int kProprio = 12, kRows = 50;

LevelSpec spec(int level) {
  LevelSpec s;
  s.level = level;
  s.horizon = level == 1 ? 1 : level == 2 ? 3 : 6;
  s.phases = level == 1 ? 0 : level == 2 ? 3 : 2;
  s.latent_dim = level == 1 ? 6 : 5;
  s.output_dim = level == 1 ? 7 : 6;  // the child's latent above level 1
  s.proprio_dim = kProprio;
  s.goal_offsets = level == 3 ? std::vector<int>{2, 4} : std::vector<int>{level == 1 ? 1 : 3};
  s.goal_dim = static_cast<int>(s.goal_offsets.size()) * kReferenceColumns;
  if (level == 2) s.logvar_min = -3.0, s.logvar_max = 0.5;
  return s;
}

LatentLevel seeded_level(int level) {
  LatentLevel out(spec(level), LevelSizes{{16, 8}, {10}, {12, 9}}, level == 3 ? 3.0f : 5.0f);
  out.init(static_cast<uint64_t>(40 + level));
  const int width = out.spec().encoder_input();
  std::vector<float> rows(static_cast<size_t>(kRows) * width);
  mpyr::nn::Random random(11, static_cast<uint64_t>(level));
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < width; ++c) {
      const double scale = c % 7 == 3 ? 0.0 : 0.1 + 0.2 * (c % 11), offset = (c % 5) - 2.0;
      rows[static_cast<size_t>(r) * width + c] =
          static_cast<float>(offset + scale * random.normal());
    }
  out.update_statistics(rows.data(), kRows);
  return out;
}

void set_activations(mpyr::nn::Checkpoint& checkpoint, const std::string& prefix, Activation hidden,
                     Activation output) {
  const double codes[2] = {static_cast<double>(hidden), static_cast<double>(output)};
  checkpoint.put(prefix + ".activation", {2}, std::span<const double>(codes, 2));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.ckpt\n", argv[0]);
    return 2;
  }
  try {
    mpyr::pyramid::PyramidModel model;
    for (int level = 1; level <= 3; ++level) model.add_level(seeded_level(level));
    mpyr::nn::Checkpoint checkpoint;
    model.save(checkpoint);
    // The activations are part of each network's saved config; LatentLevel::load reads them.
    set_activations(checkpoint, "pyramid.l1.encoder", Activation::ReLU, Activation::Identity);
    set_activations(checkpoint, "pyramid.l1.prior", Activation::ELU, Activation::Identity);
    set_activations(checkpoint, "pyramid.l1.decoder", Activation::Tanh, Activation::Tanh);
    set_activations(checkpoint, "pyramid.l2.decoder", Activation::SiLU, Activation::ELU);
    set_activations(checkpoint, "pyramid.l3.encoder", Activation::Tanh, Activation::Identity);
    set_activations(checkpoint, "pyramid.l3.decoder", Activation::ReLU, Activation::SiLU);
    checkpoint.save(argv[1]);
    mpyr::pyramid::PyramidModel::load(argv[1]);  // it must load as the export will read it
  } catch (const std::exception& error) {
    std::fprintf(stderr, "pyramid_export_sample_writer: %s\n", error.what());
    return 1;
  }
  return 0;
}
