// Which of a data-parallel run's envs a rank steps (docs/distributed.md): the run's `total` envs split
// into contiguous ranges in rank order, as evenly as the count allows, so that rank order is env
// order and N ranks of E envs are one process's N E envs.
#pragma once

#include <stdexcept>
#include <string>

namespace mpyr::rl {

struct EnvShard {
  int first = 0;  // the run-wide index of this rank's env 0
  int count = 0;  // envs of this rank
};

// Rank r of `ranks` steps envs [total r / ranks, total (r + 1) / ranks).
inline EnvShard env_shard(int total, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks || total < ranks)
    throw std::invalid_argument("env_shard: " + std::to_string(total) + " envs over " +
                                std::to_string(ranks) +
                                " ranks (each rank needs one env at least)");
  const auto at = [&](int r) {
    return static_cast<int>(static_cast<long long>(total) * r / ranks);
  };
  return {at(rank), at(rank + 1) - at(rank)};
}

}  // namespace mpyr::rl
