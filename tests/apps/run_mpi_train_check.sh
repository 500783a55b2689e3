#!/usr/bin/env bash
# CTest driver of the data-parallel training tests (mpi_train_check.cmake, docs/distributed.md). Exit 77
# (skipped, saying why) only when MPI is not available: this build has no MPI (CMake option
# MPYR_MPI off), CMake found no mpirun, or that mpirun cannot start 2 processes on this machine.
# Usage: run_mpi_train_check.sh MPYR_MPI MPIRUN CMAKE ARGS... (the cmake -P command line)
set -euo pipefail
with_mpi="$1" mpirun="$2"
shift 2
if [ "$with_mpi" != ON ]; then
  echo "SKIPPED: this mpyr was built without MPI (CMake option MPYR_MPI is $with_mpi)." >&2
  echo "         Install libopenmpi-dev and openmpi-bin (scripts/setup.sh) and reconfigure." >&2
  exit 77
fi
if [ -z "$mpirun" ] || [ ! -x "$mpirun" ]; then
  echo "SKIPPED: CMake found no mpirun (MPIEXEC_EXECUTABLE is '$mpirun'); install openmpi-bin." >&2
  exit 77
fi
# as root (CI containers) OpenMPI needs both; --oversubscribe lets 2 ranks share fewer free cores
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if ! probe="$("$mpirun" -np 2 --oversubscribe --bind-to none true 2>&1)"; then
  echo "SKIPPED: $mpirun -np 2 cannot start two processes here:" >&2
  echo "$probe" >&2
  exit 77
fi
exec "$@"
