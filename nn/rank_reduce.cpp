// Fixed-order sums over ranks: gather, then add rank 0, 1, ... in double.
#include "nn/rank_reduce.hpp"

#include <algorithm>

namespace mpyr::nn {

void RankReducer::sum(std::initializer_list<std::span<float>> buffers) {
  if (!distributed()) return;
  size_t n = 0;
  for (const std::span<float> buffer : buffers) n += buffer.size();
  if (n == 0) return;
  local_float_.resize(n);
  size_t at = 0;
  for (const std::span<float> buffer : buffers) {
    std::copy(buffer.begin(), buffer.end(), local_float_.begin() + static_cast<ptrdiff_t>(at));
    at += buffer.size();
  }
  const size_t ranks = static_cast<size_t>(size());
  gathered_float_.resize(n * ranks);
  communicator_->all_gather(std::span<const float>(local_float_), gathered_float_);
  at = 0;
  for (const std::span<float> buffer : buffers) {
    for (size_t i = 0; i < buffer.size(); ++i, ++at) {
      double total = 0.0;
      for (size_t r = 0; r < ranks; ++r) total += gathered_float_[r * n + at];
      buffer[i] = static_cast<float>(total);
    }
  }
}

void RankReducer::sum(std::span<double> values) {
  if (!distributed() || values.empty()) return;
  const size_t n = values.size(), ranks = static_cast<size_t>(size());
  gathered_.resize(n * ranks);
  communicator_->all_gather(std::span<const double>(values.data(), n), gathered_);
  for (size_t i = 0; i < n; ++i) {
    double total = 0.0;
    for (size_t r = 0; r < ranks; ++r) total += gathered_[r * n + i];
    values[i] = total;
  }
}

std::span<const int64_t> RankReducer::counts(int64_t local) {
  counts_.assign(static_cast<size_t>(size()), local);
  if (!distributed()) return counts_;
  const double value = static_cast<double>(local);  // exact below 2^53
  gathered_.resize(static_cast<size_t>(size()));
  communicator_->all_gather(std::span<const double>(&value, 1), gathered_);
  for (size_t r = 0; r < counts_.size(); ++r) counts_[r] = static_cast<int64_t>(gathered_[r]);
  return counts_;
}

std::span<const int64_t> RankReducer::update(RunningNormalizer& normalizer, const float* rows,
                                             int batch) {
  if (!distributed()) {
    normalizer.update(rows, batch);
    counts_.assign(1, batch);
    return counts_;
  }
  // per rank: [count, mean (dim), m2 (dim)]
  const size_t dim = static_cast<size_t>(normalizer.dim()), width = 1 + 2 * dim;
  const size_t ranks = static_cast<size_t>(size());
  local_.resize(width);
  local_[0] = batch;
  normalizer.batch_moments(rows, batch, local_.data() + 1, local_.data() + 1 + dim);
  gathered_.resize(width * ranks);
  communicator_->all_gather(std::span<const double>(local_), gathered_);
  // Chan's merge of the ranks' batches in rank order, into local_
  counts_.resize(ranks);
  double count = 0.0;
  double* mean = local_.data() + 1;
  double* m2 = local_.data() + 1 + dim;
  std::fill(local_.begin(), local_.end(), 0.0);
  for (size_t r = 0; r < ranks; ++r) {
    const double* part = gathered_.data() + r * width;
    const double n = part[0];
    counts_[r] = static_cast<int64_t>(n);
    if (n <= 0.0) continue;
    const double total = count + n;
    for (size_t d = 0; d < dim; ++d) {
      const double delta = part[1 + d] - mean[d];
      mean[d] += delta * n / total;
      m2[d] += part[1 + dim + d] + delta * delta * count * n / total;
    }
    count = total;
  }
  normalizer.add_moments(count, mean, m2);
  return counts_;
}

int64_t offset_of_rank(std::span<const int64_t> counts, int rank) {
  int64_t offset = 0;
  for (int r = 0; r < rank; ++r) offset += counts[static_cast<size_t>(r)];
  return offset;
}

int64_t total_count(std::span<const int64_t> counts) {
  int64_t total = 0;
  for (const int64_t c : counts) total += c;
  return total;
}

}  // namespace mpyr::nn
