// MPI_COMM_WORLD behind nn::Communicator: gathers and broadcasts only (no MPI reductions).
#include "nn/mpi_communicator.hpp"

#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace mpyr::nn {
namespace {

int checked_count(size_t count, const char* what) {
  if (count > static_cast<size_t>(std::numeric_limits<int>::max()))
    throw std::length_error(std::string("MpiCommunicator::") + what + ": " + std::to_string(count) +
                            " elements exceed MPI's int counts");
  return static_cast<int>(count);
}

void check_gather_sizes(size_t local, size_t all, int ranks, const char* what) {
  if (all != local * static_cast<size_t>(ranks))
    throw std::invalid_argument(std::string("MpiCommunicator::") + what + ": " +
                                std::to_string(ranks) + " ranks of " + std::to_string(local) +
                                " values into room for " + std::to_string(all));
}

}  // namespace

MpiCommunicator::MpiCommunicator(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::all_gather(std::span<const double> local, std::span<double> all) {
  check_gather_sizes(local.size(), all.size(), size_, "all_gather");
  const int count = checked_count(local.size(), "all_gather");
  MPI_Allgather(local.data(), count, MPI_DOUBLE, all.data(), count, MPI_DOUBLE, MPI_COMM_WORLD);
}

void MpiCommunicator::all_gather(std::span<const float> local, std::span<float> all) {
  check_gather_sizes(local.size(), all.size(), size_, "all_gather");
  const int count = checked_count(local.size(), "all_gather");
  MPI_Allgather(local.data(), count, MPI_FLOAT, all.data(), count, MPI_FLOAT, MPI_COMM_WORLD);
}

void MpiCommunicator::all_gather_varying(std::span<const float> local,
                                         std::span<const int64_t> counts, std::span<float> all) {
  if (counts.size() != static_cast<size_t>(size_) ||
      counts[static_cast<size_t>(rank_)] != static_cast<int64_t>(local.size()))
    throw std::invalid_argument("MpiCommunicator::all_gather_varying: counts do not match");
  std::vector<int> receive(static_cast<size_t>(size_)), offsets(static_cast<size_t>(size_));
  size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[static_cast<size_t>(r)] = checked_count(total, "all_gather_varying");
    receive[static_cast<size_t>(r)] =
        checked_count(static_cast<size_t>(counts[static_cast<size_t>(r)]), "all_gather_varying");
    total += static_cast<size_t>(counts[static_cast<size_t>(r)]);
  }
  if (all.size() != total)
    throw std::invalid_argument("MpiCommunicator::all_gather_varying: " + std::to_string(total) +
                                " values into room for " + std::to_string(all.size()));
  MPI_Allgatherv(local.data(), checked_count(local.size(), "all_gather_varying"), MPI_FLOAT,
                 all.data(), receive.data(), offsets.data(), MPI_FLOAT, MPI_COMM_WORLD);
}

void MpiCommunicator::broadcast(std::vector<std::byte>& bytes, int root) {
  uint64_t size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, root, MPI_COMM_WORLD);
  bytes.resize(static_cast<size_t>(size));
  MPI_Bcast(bytes.data(), checked_count(bytes.size(), "broadcast"), MPI_BYTE, root, MPI_COMM_WORLD);
}

std::vector<std::vector<std::byte>> MpiCommunicator::gather(std::span<const std::byte> bytes,
                                                            int root) {
  const int count = checked_count(bytes.size(), "gather");
  std::vector<int> counts(rank_ == root ? static_cast<size_t>(size_) : 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, root, MPI_COMM_WORLD);
  std::vector<int> offsets(counts.size());
  size_t total = 0;
  for (size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = checked_count(total, "gather");
    total += static_cast<size_t>(counts[r]);
  }
  std::vector<std::byte> all(total);
  MPI_Gatherv(bytes.data(), count, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
              root, MPI_COMM_WORLD);
  std::vector<std::vector<std::byte>> result;
  for (size_t r = 0; r < counts.size(); ++r)
    result.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return result;
}

void MpiCommunicator::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

}  // namespace mpyr::nn
