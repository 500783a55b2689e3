// The envs of a data-parallel run's ranks: contiguous, in rank order, covering every env once,
// as even as the count allows; fewer envs than ranks is refused.
#include "rl/env_shard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace mpyr::rl {
namespace {

TEST(EnvShard, SplitsTheRunsEnvsInRankOrder) {
  for (const int total : {1, 2, 7, 48, 1000}) {
    for (int ranks = 1; ranks <= std::min(total, 5); ++ranks) {
      int next = 0;
      for (int r = 0; r < ranks; ++r) {
        const EnvShard shard = env_shard(total, r, ranks);
        EXPECT_EQ(shard.first, next) << total << " envs, rank " << r << " of " << ranks;
        EXPECT_GE(shard.count, total / ranks);
        EXPECT_LE(shard.count, total / ranks + 1);
        next += shard.count;
      }
      EXPECT_EQ(next, total);
    }
  }
  EXPECT_EQ(env_shard(48, 1, 2).first, 24);
  EXPECT_THROW(env_shard(1, 0, 2), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::rl
