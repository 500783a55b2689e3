// Reductions over the ranks of a data-parallel run in a fixed order: every rank's values are
// gathered (nn/communicator.hpp) and summed in rank order 0, 1, ..., N-1 in double, so every rank
// holds the same bits and a rerun with the same ranks repeats them (MPI_Allreduce may sum in any
// order). With one rank every call leaves its input as it is, bit for bit.
// Buffers are kept between calls: a call allocates only when its sizes grow.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include "nn/communicator.hpp"
#include "nn/normalizer.hpp"

namespace mpyr::nn {

class RankReducer {
 public:
  explicit RankReducer(Communicator& communicator) : communicator_(&communicator) {}

  Communicator& communicator() const { return *communicator_; }
  int rank() const { return communicator_->rank(); }
  int size() const { return communicator_->size(); }
  bool distributed() const { return communicator_->size() > 1; }

  // values[i] := sum over ranks of values[i] (in place; the same length on every rank). The
  // buffers of a list (e.g. several networks' gradients) travel in one gather.
  void sum(std::span<float> values) { sum({values}); }
  void sum(std::initializer_list<std::span<float>> buffers);
  void sum(std::span<double> values);
  // Every rank's `local` in rank order [size()] (e.g. rows per rank), valid until the next call.
  std::span<const int64_t> counts(int64_t local);
  // Updates `normalizer` with the union of every rank's rows [batch, dim] as one batch (each
  // rank's two-pass moments, merged in rank order); returns every rank's batch, as counts().
  // With one rank: normalizer.update(rows, batch).
  std::span<const int64_t> update(RunningNormalizer& normalizer, const float* rows, int batch);

 private:
  Communicator* communicator_;
  std::vector<float> local_float_, gathered_float_;
  std::vector<double> local_, gathered_;
  std::vector<int64_t> counts_;
};

// Sum of counts[0 .. rank): where rank `rank`'s rows start in the concatenation over ranks.
int64_t offset_of_rank(std::span<const int64_t> counts, int rank);
int64_t total_count(std::span<const int64_t> counts);

}  // namespace mpyr::nn
