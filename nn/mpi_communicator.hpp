// The communicator of a run started by mpirun: MPI_COMM_WORLD (OpenMPI from Debian; compiled only
// with the CMake option MPYR_MPI). The header does not include mpi.h, so nothing that includes it
// needs MPI's headers; only apps/ creates one.
#pragma once

#include "nn/communicator.hpp"

namespace mpyr::nn {

class MpiCommunicator final : public Communicator {
 public:
  // MPI_Init_thread (funneled: only the main thread calls MPI, OpenMP workers never do).
  MpiCommunicator(int* argc, char*** argv);
  // MPI_Finalize.
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void all_gather(std::span<const double> local, std::span<double> all) override;
  void all_gather(std::span<const float> local, std::span<float> all) override;
  void all_gather_varying(std::span<const float> local, std::span<const int64_t> counts,
                          std::span<float> all) override;
  void broadcast(std::vector<std::byte>& bytes, int root) override;
  std::vector<std::vector<std::byte>> gather(std::span<const std::byte> bytes, int root) override;

  // Ends every rank of the job with `code` (MPI_Abort): after an error on one rank, the others
  // would otherwise wait in their next collective forever.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace mpyr::nn
