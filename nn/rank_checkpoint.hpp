// A data-parallel run's checkpoint as one file: rank 0's tensors under their own names (what a
// one-rank run writes, so evaluation and export read it unchanged), every other rank's tensors
// that differ from rank 0's (its envs' state, its carried decisions; the replicated networks and
// optimiser moments do not) as "rank<r>/<name>", and the rank count as "parallel.ranks". A
// one-rank run's checkpoint is left exactly as its learner saved it.
#pragma once

#include <string>

#include "nn/checkpoint.hpp"
#include "nn/communicator.hpp"

namespace mpyr::nn {

// Called by every rank with its own checkpoint; the merged checkpoint on root, an empty one on
// the other ranks (with one rank: `local` itself).
Checkpoint gather_rank_checkpoints(Communicator& communicator, const Checkpoint& local);
// Rank `rank`'s checkpoint out of a merged one (its own tensors over rank 0's). Throws
// CheckpointError naming both counts when `merged` was written by another number of ranks than
// `ranks`.
Checkpoint rank_checkpoint(const Checkpoint& merged, int rank, int ranks);
// How many ranks wrote `checkpoint` (1 without parallel.ranks).
int checkpoint_ranks(const Checkpoint& checkpoint);
// The name rank `rank`'s copy of tensor `name` has in a merged checkpoint.
std::string rank_tensor_name(int rank, const std::string& name);

}  // namespace mpyr::nn
