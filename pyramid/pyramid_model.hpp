// The pyramid: its levels from level 1 up, saved and loaded as one atomic, versioned checkpoint
// (pyramid.format, pyramid.levels, then each level under pyramid.l<k>). A loaded pyramid is frozen
// by use: evaluation, probes and downstream training only run its networks forward.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"
#include "pyramid/latent_level.hpp"

namespace mpyr::pyramid {

class PyramidModel {
 public:
  static constexpr int kFormat = 1;

  void add_level(LatentLevel level);
  int num_levels() const { return static_cast<int>(levels_.size()); }
  // level is 1-based, as in the paper.
  LatentLevel& level(int level) { return levels_.at(static_cast<size_t>(level - 1)); }
  const LatentLevel& level(int level) const { return levels_.at(static_cast<size_t>(level - 1)); }
  void set_matmul_precision(nn::MatmulPrecision precision);

  void save(nn::Checkpoint& checkpoint) const;
  void save(const std::filesystem::path& path) const;  // atomic (nn::Checkpoint::save)
  // Throws nn::CheckpointError naming the file and tensor for a missing level, another format
  // version or inconsistent shapes.
  // levels > 0: only levels 1..levels (the frozen levels under a run's trained one).
  static PyramidModel load(const nn::Checkpoint& checkpoint, int levels = 0);
  static PyramidModel load(const std::filesystem::path& path, int levels = 0);

  static std::string level_prefix(int level) { return "pyramid.l" + std::to_string(level); }

 private:
  std::vector<LatentLevel> levels_;
};

}  // namespace mpyr::pyramid
