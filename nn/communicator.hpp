// The processes of a data-parallel run as the learners see them: rank r of size() ranks and the
// few collectives training needs. Learners include this header, never mpi.h; the MPI
// implementation is nn/mpi_communicator.hpp (built with MPYR_MPI), the single-process one below.
// Every collective is called by every rank, in the same order, with the same sizes. None reduces
// in a library-chosen order: sums over ranks are gathers summed in rank order
// (nn/rank_reduce.hpp), so a run gives the same bits on every rerun with the same ranks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mpyr::nn {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }

  // all: [size() * local.size()], rank r's `local` at offset r * local.size(); local has the same
  // length on every rank.
  virtual void all_gather(std::span<const double> local, std::span<double> all) = 0;
  virtual void all_gather(std::span<const float> local, std::span<float> all) = 0;
  // counts[r] (the same on every rank) values from rank r, concatenated in rank order into all
  // [sum of counts].
  virtual void all_gather_varying(std::span<const float> local, std::span<const int64_t> counts,
                                  std::span<float> all) = 0;
  // root's bytes to every rank (resized on the others).
  virtual void broadcast(std::vector<std::byte>& bytes, int root) = 0;
  // Every rank's bytes on root, in rank order; empty on the other ranks.
  virtual std::vector<std::vector<std::byte>> gather(std::span<const std::byte> bytes,
                                                     int root) = 0;
};

// One process: rank 0 of 1; every collective copies its input.
class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void all_gather(std::span<const double> local, std::span<double> all) override;
  void all_gather(std::span<const float> local, std::span<float> all) override;
  void all_gather_varying(std::span<const float> local, std::span<const int64_t> counts,
                          std::span<float> all) override;
  void broadcast(std::vector<std::byte>&, int) override {}
  std::vector<std::vector<std::byte>> gather(std::span<const std::byte> bytes, int root) override;
};

// The process-wide single-process communicator, the default of every learner.
Communicator& single_process();

}  // namespace mpyr::nn
