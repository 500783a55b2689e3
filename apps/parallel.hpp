// The ranks of this process's run (docs/distributed.md): MPI_COMM_WORLD when mpyr was started by mpirun
// and built with MPI (CMake option MPYR_MPI), one process otherwise, so that `mpyr` without
// mpirun runs exactly as a build without MPI does. Only the training commands ask for it, and MPI
// is initialised on that first request.
#pragma once

#include "nn/communicator.hpp"

namespace mpyr::apps {

// The run's communicator. Throws when an MPI launcher started several ranks but this build has no
// MPI (each would train alone into the same run directory).
nn::Communicator& world();
// Whether world() has several ranks (false before its first call).
bool world_is_parallel();
// Rank 0, or one process: the rank that prints and writes.
bool world_root();
// The end of main: MPI_Finalize when MPI was initialised.
void finish_world();
// On rank 0 of several: "<label>: data parallel over N ranks of E envs each" (E's range when they
// differ); nothing with one rank.
void print_ranks(const char* label, const nn::Communicator& ranks, int total_envs);
// After an error that may have struck some ranks only: with several ranks, ends them all
// (MPI_Abort with `code`), since the others would wait in their next collective forever.
void abort_world_after_error(int code);

}  // namespace mpyr::apps
