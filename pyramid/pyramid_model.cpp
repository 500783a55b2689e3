// PyramidModel: levels and their one-file checkpoint.
#include "pyramid/pyramid_model.hpp"

#include <stdexcept>

namespace mpyr::pyramid {

void PyramidModel::add_level(LatentLevel level) {
  if (level.spec().level != num_levels() + 1)
    throw std::invalid_argument(
        "PyramidModel::add_level: level " + std::to_string(level.spec().level) + " after " +
        std::to_string(num_levels()) + " levels; levels are added bottom-up");
  levels_.push_back(std::move(level));
}

void PyramidModel::set_matmul_precision(nn::MatmulPrecision precision) {
  for (LatentLevel& level : levels_) level.set_matmul_precision(precision);
}

void PyramidModel::save(nn::Checkpoint& checkpoint) const {
  const double header[2] = {static_cast<double>(kFormat), static_cast<double>(num_levels())};
  checkpoint.put("pyramid.format", {1}, std::span<const double>(header, 1));
  checkpoint.put("pyramid.levels", {1}, std::span<const double>(header + 1, 1));
  for (int l = 1; l <= num_levels(); ++l) level(l).save(checkpoint, level_prefix(l));
}

void PyramidModel::save(const std::filesystem::path& path) const {
  nn::Checkpoint checkpoint;
  save(checkpoint);
  checkpoint.save(path);
}

PyramidModel PyramidModel::load(const nn::Checkpoint& checkpoint, int wanted) {
  double format = 0.0, levels = 0.0;
  checkpoint.get("pyramid.format", {1}, std::span<double>(&format, 1));
  if (format != kFormat)
    throw nn::CheckpointError(checkpoint.source() + ": tensor pyramid.format: version " +
                              std::to_string(format) + ", this build reads version " +
                              std::to_string(kFormat));
  checkpoint.get("pyramid.levels", {1}, std::span<double>(&levels, 1));
  if (wanted > static_cast<int>(levels))
    throw nn::CheckpointError(checkpoint.source() + ": tensor pyramid.levels: " +
                              std::to_string(static_cast<int>(levels)) + " level(s), " +
                              std::to_string(wanted) + " asked for");
  PyramidModel model;
  for (int l = 1; l <= (wanted > 0 ? wanted : static_cast<int>(levels)); ++l) {
    LatentLevel level = LatentLevel::load(checkpoint, level_prefix(l));
    if (level.spec().level != l)
      throw nn::CheckpointError(checkpoint.source() + ": tensor " + level_prefix(l) +
                                ".spec: says level " + std::to_string(level.spec().level) +
                                ", stored as level " + std::to_string(l));
    model.add_level(std::move(level));
  }
  return model;
}

PyramidModel PyramidModel::load(const std::filesystem::path& path, int levels) {
  return load(nn::Checkpoint::load(path), levels);
}

}  // namespace mpyr::pyramid
