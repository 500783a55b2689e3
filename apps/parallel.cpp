// Which communicator a run gets: MPI's under an MPI launcher, the single process otherwise.
#include "apps/parallel.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#ifdef MPYR_HAVE_MPI
#include "nn/mpi_communicator.hpp"
#endif

namespace mpyr::apps {
namespace {

// The rank count an MPI launcher announced in the environment (OpenMPI's mpirun, MPICH's
// Hydra), 0 when none started this process.
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::atoi(value);
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

#ifdef MPYR_HAVE_MPI
std::unique_ptr<nn::MpiCommunicator>& mpi() {
  static std::unique_ptr<nn::MpiCommunicator> instance;
  return instance;
}
#endif
nn::Communicator* g_world = nullptr;

}  // namespace

nn::Communicator& world() {
  if (g_world) return *g_world;
  const int ranks = launched_ranks();
#ifdef MPYR_HAVE_MPI
  if (ranks > 0) {
    mpi() = std::make_unique<nn::MpiCommunicator>(nullptr, nullptr);
    g_world = mpi().get();
    return *g_world;
  }
#else
  if (ranks > 1)
    throw std::runtime_error("started by mpirun with " + std::to_string(ranks) +
                             " ranks, but this mpyr was built without MPI (CMake option "
                             "MPYR_MPI; docs/distributed.md): every rank would train alone");
#endif
  g_world = &nn::single_process();
  return *g_world;
}

bool world_is_parallel() { return g_world && g_world->size() > 1; }

bool world_root() { return !g_world || g_world->is_root(); }

void finish_world() {
#ifdef MPYR_HAVE_MPI
  if (mpi()) g_world = nullptr;
  mpi().reset();
#endif
}

void print_ranks(const char* label, const nn::Communicator& ranks, int total_envs) {
  if (ranks.size() == 1 || !ranks.is_root()) return;
  const int fewest = total_envs / ranks.size();
  const int most = fewest + (total_envs % ranks.size() ? 1 : 0);
  char each[32];
  if (most > fewest)
    std::snprintf(each, sizeof(each), "%d-%d", fewest, most);
  else
    std::snprintf(each, sizeof(each), "%d", fewest);
  std::fprintf(stderr, "%s: data parallel over %d ranks of %s envs each (%d in all)\n", label,
               ranks.size(), each, total_envs);
}

void abort_world_after_error(int code) {
#ifdef MPYR_HAVE_MPI
  if (mpi() && mpi()->size() > 1) mpi()->abort(code);
#endif
  (void)code;
}

}  // namespace mpyr::apps
