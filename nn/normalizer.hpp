// Running mean / standard deviation of observations, applied as (x - mean) / sqrt(var + eps)
// clipped to [-clip, clip] (5 by default). Statistics are kept in double and merge exactly like
// one pass over the union of the data (Chan et al.), so workers can each update and then merge.
#pragma once

#include <span>
#include <vector>

#include "nn/tensor.hpp"

namespace mpyr::nn {

class RunningNormalizer {
 public:
  explicit RunningNormalizer(int dim, double epsilon = 1e-5, float clip = 5.0f);

  // Adds a batch [batch, dim]; the batch's own mean and variance are two-pass. Allocates nothing.
  void update(const float* rows, int batch);
  void merge(const RunningNormalizer& other);
  // What update() does in two halves, for batches spread over ranks (nn/rank_reduce.hpp): the
  // two-pass mean and sum of squared deviations (M2) of rows [batch, dim] into mean and m2 [dim],
  // and adding a batch of `count` rows given by its mean and M2 (Chan's merge).
  void batch_moments(const float* rows, int batch, double* mean, double* m2) const;
  void add_moments(double count, const double* mean, const double* m2);
  // out may alias in. With no data yet, the identity map (mean 0, variance 1) is used.
  void normalize(const float* in, float* out, int batch) const;

  int dim() const { return dim_; }
  double count() const { return count_; }
  double epsilon() const { return epsilon_; }
  float clip() const { return clip_; }
  std::span<const double> mean() const { return mean_; }
  // Population variance (M2 / count).
  std::vector<double> variance() const;
  // The float affine map of normalize(): out = clamp(in * scale + shift, -clip, clip) with
  // scale = 1 / sqrt(variance + epsilon), shift = -mean * scale (1 and 0 with no data yet).
  std::span<const float> scale() const { return {scale_.data(), scale_.size()}; }
  std::span<const float> shift() const { return {shift_.data(), shift_.size()}; }
  // Makes this normaliser's statistics exactly those of columns [first, first + dim()) of
  // `source` (same count, mean and sum of squares), so it normalises those columns bit for bit
  // as `source` does. Throws std::invalid_argument when the columns do not fit.
  void copy_columns(const RunningNormalizer& source, int first);
  // For checkpoints: restores count, mean and population variance.
  void set_state(double count, std::span<const double> mean, std::span<const double> variance);

 private:
  void refresh_affine();

  int dim_;
  double epsilon_;
  float clip_;
  double count_ = 0.0;
  std::vector<double> mean_;
  std::vector<double> m2_;  // sum of squared deviations from mean_
  std::vector<double> batch_mean_;
  std::vector<double> batch_m2_;
  // normalize() computes x * scale + shift in float; refreshed after every change.
  AlignedVector<float> scale_;
  AlignedVector<float> shift_;
};

}  // namespace mpyr::nn
