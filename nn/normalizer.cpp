// Running normaliser: batch statistics, Chan's merge, and the clipped affine map.
#include "nn/normalizer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpyr::nn {

RunningNormalizer::RunningNormalizer(int dim, double epsilon, float clip)
    : dim_(dim),
      epsilon_(epsilon),
      clip_(clip),
      mean_(static_cast<size_t>(dim), 0.0),
      m2_(static_cast<size_t>(dim), 0.0),
      batch_mean_(static_cast<size_t>(dim), 0.0),
      batch_m2_(static_cast<size_t>(dim), 0.0),
      scale_(static_cast<size_t>(dim), 1.0f),
      shift_(static_cast<size_t>(dim), 0.0f) {
  if (dim <= 0) throw std::invalid_argument("RunningNormalizer: dim must be positive");
  refresh_affine();
}

void RunningNormalizer::update(const float* rows, int batch) {
  if (batch <= 0) return;
  batch_moments(rows, batch, batch_mean_.data(), batch_m2_.data());
  add_moments(batch, batch_mean_.data(), batch_m2_.data());
}

void RunningNormalizer::batch_moments(const float* rows, int batch, double* mean,
                                      double* m2) const {
  std::fill(mean, mean + dim_, 0.0);
  std::fill(m2, m2 + dim_, 0.0);
  if (batch <= 0) return;
  for (int r = 0; r < batch; ++r)
    for (int d = 0; d < dim_; ++d) mean[d] += rows[static_cast<int64_t>(r) * dim_ + d];
  for (int d = 0; d < dim_; ++d) mean[d] /= batch;
  for (int r = 0; r < batch; ++r) {
    for (int d = 0; d < dim_; ++d) {
      const double deviation = rows[static_cast<int64_t>(r) * dim_ + d] - mean[d];
      m2[d] += deviation * deviation;
    }
  }
}

void RunningNormalizer::add_moments(double count, const double* mean, const double* m2) {
  if (count <= 0.0) return;
  const double total = count_ + count;
  for (size_t d = 0; d < mean_.size(); ++d) {
    const double delta = mean[d] - mean_[d];
    mean_[d] += delta * count / total;
    m2_[d] += m2[d] + delta * delta * count_ * count / total;
  }
  count_ = total;
  refresh_affine();
}

void RunningNormalizer::merge(const RunningNormalizer& other) {
  if (other.dim_ != dim_)
    throw std::invalid_argument("RunningNormalizer::merge: dim " + std::to_string(other.dim_) +
                                " does not match " + std::to_string(dim_));
  if (other.count_ == 0.0) return;
  const double total = count_ + other.count_;
  for (size_t d = 0; d < mean_.size(); ++d) {
    const double delta = other.mean_[d] - mean_[d];
    mean_[d] += delta * other.count_ / total;
    m2_[d] += other.m2_[d] + delta * delta * count_ * other.count_ / total;
  }
  count_ = total;
  refresh_affine();
}

std::vector<double> RunningNormalizer::variance() const {
  std::vector<double> result(mean_.size(), 1.0);
  if (count_ > 0.0)
    for (size_t d = 0; d < result.size(); ++d) result[d] = m2_[d] / count_;
  return result;
}

void RunningNormalizer::copy_columns(const RunningNormalizer& source, int first) {
  if (first < 0 || first + dim_ > source.dim_)
    throw std::invalid_argument("RunningNormalizer::copy_columns: columns [" + std::to_string(first) + ", " +
                                std::to_string(first + dim_) + ") of a normaliser of dim " +
                                std::to_string(source.dim_));
  count_ = source.count_;
  std::copy_n(source.mean_.begin() + first, dim_, mean_.begin());
  std::copy_n(source.m2_.begin() + first, dim_, m2_.begin());
  refresh_affine();
}

void RunningNormalizer::set_state(double count, std::span<const double> mean,
                                  std::span<const double> variance) {
  if (mean.size() != mean_.size() || variance.size() != mean_.size())
    throw std::invalid_argument("RunningNormalizer::set_state: expected " +
                                std::to_string(mean_.size()) + " values, got mean " +
                                std::to_string(mean.size()) + " and variance " +
                                std::to_string(variance.size()));
  count_ = count;
  for (size_t d = 0; d < mean_.size(); ++d) {
    mean_[d] = mean[d];
    m2_[d] = variance[d] * count;
  }
  refresh_affine();
}

void RunningNormalizer::refresh_affine() {
  for (size_t d = 0; d < mean_.size(); ++d) {
    const double var = count_ > 0.0 ? m2_[d] / count_ : 1.0;
    const double inv_std = 1.0 / std::sqrt(var + epsilon_);
    scale_[d] = static_cast<float>(inv_std);
    shift_[d] = static_cast<float>(-mean_[d] * inv_std);
  }
}

void RunningNormalizer::normalize(const float* in, float* out, int batch) const {
  const float* scale = scale_.data();
  const float* shift = shift_.data();
  for (int r = 0; r < batch; ++r) {
    const int64_t base = static_cast<int64_t>(r) * dim_;
    for (int d = 0; d < dim_; ++d)
      out[base + d] = std::clamp(in[base + d] * scale[d] + shift[d], -clip_, clip_);
  }
}

}  // namespace mpyr::nn
