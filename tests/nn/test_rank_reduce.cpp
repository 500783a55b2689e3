// The data-parallel pieces of nn without MPI: ranks are threads sharing a ThreadCommunicator.
// Sums over ranks are the same bits on every rank and in rank order; the observation statistics
// over ranks are those of one batch of every rank's rows; a rank's random draws continue the one
// stream; a merged checkpoint gives each rank its own state back and refuses another rank count.
#include <gtest/gtest.h>

#include <barrier>
#include <cstring>
#include <functional>
#include <thread>
#include <vector>

#include "nn/communicator.hpp"
#include "nn/normalizer.hpp"
#include "nn/random.hpp"
#include "nn/rank_checkpoint.hpp"
#include "nn/rank_reduce.hpp"

namespace mpyr::nn {
namespace {

// What the ranks' threads share: one slot per rank and a barrier between the phases.
struct ThreadGroup {
  explicit ThreadGroup(int ranks) : barrier(ranks), slots(static_cast<size_t>(ranks)) {}
  std::barrier<> barrier;
  std::vector<std::vector<std::byte>> slots;
};

class ThreadCommunicator final : public Communicator {
 public:
  ThreadCommunicator(ThreadGroup& group, int rank) : group_(group), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(group_.slots.size()); }
  void all_gather(std::span<const double> local, std::span<double> all) override {
    gather_all(std::as_bytes(local), std::as_writable_bytes(all));
  }
  void all_gather(std::span<const float> local, std::span<float> all) override {
    gather_all(std::as_bytes(local), std::as_writable_bytes(all));
  }
  void all_gather_varying(std::span<const float> local, std::span<const int64_t>,
                          std::span<float> all) override {
    gather_all(std::as_bytes(local), std::as_writable_bytes(all));
  }
  void broadcast(std::vector<std::byte>& bytes, int root) override {
    if (rank_ == root) group_.slots[static_cast<size_t>(root)] = bytes;
    group_.barrier.arrive_and_wait();
    bytes = group_.slots[static_cast<size_t>(root)];
    group_.barrier.arrive_and_wait();
  }
  std::vector<std::vector<std::byte>> gather(std::span<const std::byte> bytes, int root) override {
    group_.slots[static_cast<size_t>(rank_)].assign(bytes.begin(), bytes.end());
    group_.barrier.arrive_and_wait();
    std::vector<std::vector<std::byte>> result;
    if (rank_ == root) result = group_.slots;
    group_.barrier.arrive_and_wait();
    return result;
  }

 private:
  // every rank's bytes concatenated in rank order (all_gather and all_gather_varying alike)
  void gather_all(std::span<const std::byte> local, std::span<std::byte> all) {
    group_.slots[static_cast<size_t>(rank_)].assign(local.begin(), local.end());
    group_.barrier.arrive_and_wait();
    size_t at = 0;
    for (const auto& slot : group_.slots) {
      ASSERT_LE(at + slot.size(), all.size());
      std::memcpy(all.data() + at, slot.data(), slot.size());
      at += slot.size();
    }
    EXPECT_EQ(at, all.size());
    group_.barrier.arrive_and_wait();
  }

  ThreadGroup& group_;
  int rank_;
};

// Runs body(communicator) on `ranks` threads, one rank each.
void on_ranks(int ranks, const std::function<void(Communicator&)>& body) {
  ThreadGroup group(ranks);
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
    threads.emplace_back([&, r] {
      ThreadCommunicator communicator(group, r);
      body(communicator);
    });
  for (std::thread& thread : threads) thread.join();
}

TEST(RankReduce, SumsInRankOrderWithTheSameBitsOnEveryRank) {
  constexpr int kRanks = 3;
  std::vector<std::vector<float>> results(kRanks);
  std::vector<double> doubles(kRanks);
  on_ranks(kRanks, [&](Communicator& communicator) {
    const int r = communicator.rank();
    // values whose float sum depends on the order: 1e8 + 1 - 1e8
    std::vector<float> a = {r == 0 ? 1e8f : (r == 1 ? 1.0f : -1e8f), static_cast<float>(r)};
    std::vector<float> b = {0.5f * static_cast<float>(r + 1)};
    RankReducer reducer(communicator);
    reducer.sum({std::span<float>(a), std::span<float>(b)});
    double d = 0.1 * (r + 1);
    reducer.sum(std::span<double>(&d, 1));
    results[static_cast<size_t>(r)] = {a[0], a[1], b[0]};
    doubles[static_cast<size_t>(r)] = d;
  });
  // summed in double in rank order: (1e8 + 1) - 1e8 = 1 exactly
  const std::vector<float> expected = {1.0f, 3.0f, 3.0f};
  for (int r = 0; r < kRanks; ++r) {
    EXPECT_EQ(results[static_cast<size_t>(r)], expected) << "rank " << r;
    EXPECT_EQ(doubles[static_cast<size_t>(r)], (0.1 + 0.2) + 0.30000000000000004);
  }
}

TEST(RankReduce, OneRankLeavesValuesAlone) {
  RankReducer reducer(single_process());
  std::vector<float> values = {1.5f, -2.0f};
  reducer.sum(std::span<float>(values));
  EXPECT_EQ(values, (std::vector<float>{1.5f, -2.0f}));
  const auto counts = reducer.counts(7);
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts[0], 7);
}

TEST(RankReduce, NormalizerOverRanksIsOneBatchOfEveryRanksRows) {
  constexpr int kRanks = 3, kDim = 4;
  const int rows_of[kRanks] = {5, 0, 9};  // a rank without rows still takes part
  std::vector<std::vector<float>> rows(kRanks);
  std::vector<float> all_rows;
  Random random(3);
  for (int r = 0; r < kRanks; ++r)
    for (int i = 0; i < rows_of[r] * kDim; ++i) {
      rows[static_cast<size_t>(r)].push_back(static_cast<float>(10.0 + 2.0 * random.normal()));
      all_rows.push_back(rows[static_cast<size_t>(r)].back());
    }
  RunningNormalizer one(kDim);
  one.update(all_rows.data(), 3);  // an earlier batch the ranks also saw
  one.update(all_rows.data() + 3 * kDim, 11);
  std::vector<RunningNormalizer> per_rank(kRanks, RunningNormalizer(kDim));
  std::vector<std::vector<int64_t>> counts(kRanks);
  on_ranks(kRanks, [&](Communicator& communicator) {
    const size_t r = static_cast<size_t>(communicator.rank());
    RankReducer reducer(communicator);
    per_rank[r].update(all_rows.data(), 3);
    // this rank's part of the 11 rows [3, 14): rank 0 rows 3-4, rank 2 rows 5-13
    const int first = r == 0 ? 3 : 5, count = r == 0 ? 2 : (r == 2 ? 9 : 0);
    const auto c = reducer.update(per_rank[r], all_rows.data() + first * kDim, count);
    counts[r].assign(c.begin(), c.end());
  });
  for (int r = 0; r < kRanks; ++r) {
    const RunningNormalizer& n = per_rank[static_cast<size_t>(r)];
    EXPECT_EQ(counts[static_cast<size_t>(r)], (std::vector<int64_t>{2, 0, 9}));
    EXPECT_EQ(n.count(), one.count());
    const std::vector<double> variance = n.variance(), expected = one.variance();
    for (int d = 0; d < kDim; ++d) {
      EXPECT_NEAR(n.mean()[static_cast<size_t>(d)], one.mean()[static_cast<size_t>(d)], 1e-12);
      EXPECT_NEAR(variance[static_cast<size_t>(d)], expected[static_cast<size_t>(d)], 1e-10);
      // every rank holds the same bits
      EXPECT_EQ(n.mean()[static_cast<size_t>(d)], per_rank[0].mean()[static_cast<size_t>(d)]);
    }
  }
}

TEST(RankReduce, DiscardedDrawsContinueTheOneStream) {
  for (int skipped = 0; skipped < 7; ++skipped) {
    for (const bool spare_first : {false, true}) {
      Random whole(11, 4), part(11, 4);
      if (spare_first) {  // both have drawn one normal: a spare is pending
        whole.normal();
        part.normal();
      }
      for (int i = 0; i < skipped; ++i) whole.normal();
      part.discard_normals(static_cast<uint64_t>(skipped));
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ(whole.normal(), part.normal()) << skipped << " skipped, spare " << spare_first;
    }
  }
  Random whole(5), part(5);
  for (int i = 0; i < 4; ++i) whole.uniform();
  part.discard(4);
  EXPECT_EQ(whole.uniform(), part.uniform());
}

TEST(RankCheckpoint, EachRankGetsItsOwnStateBackAndTheRankCountIsChecked) {
  constexpr int kRanks = 2;
  Checkpoint merged;
  on_ranks(kRanks, [&](Communicator& communicator) {
    const int r = communicator.rank();
    Checkpoint local;
    const std::vector<float> shared = {1.0f, 2.0f};
    const std::vector<double> own = {static_cast<double>(r), 10.0 + r};
    local.put("net.w", {2}, std::span<const float>(shared));
    local.put("env.state", {2}, std::span<const double>(own));
    Checkpoint gathered = gather_rank_checkpoints(communicator, local);
    if (communicator.is_root()) merged = gathered;
  });
  EXPECT_EQ(checkpoint_ranks(merged), 2);
  EXPECT_TRUE(merged.contains("rank1/env.state"));
  EXPECT_FALSE(merged.contains("rank1/net.w"));  // the same on both ranks: kept once
  for (int r = 0; r < kRanks; ++r) {
    const Checkpoint view = rank_checkpoint(merged, r, kRanks);
    std::vector<double> state(2);
    view.get("env.state", {2}, std::span<double>(state));
    EXPECT_EQ(state, (std::vector<double>{static_cast<double>(r), 10.0 + r}));
    std::vector<float> w(2);
    view.get("net.w", {2}, std::span<float>(w));
    EXPECT_EQ(w, (std::vector<float>{1.0f, 2.0f}));
  }
  try {
    rank_checkpoint(merged, 0, 3);
    FAIL() << "a checkpoint of 2 ranks was read by 3";
  } catch (const CheckpointError& error) {
    EXPECT_NE(
        std::string(error.what()).find("a run of 2 rank(s); resume it with mpirun -np 2, not 3"),
        std::string::npos)
        << error.what();
  }
  // one process: the checkpoint as the learner saved it, no rank count added
  Checkpoint local;
  const std::vector<float> w = {3.0f};
  local.put("net.w", {1}, std::span<const float>(w));
  const Checkpoint alone = gather_rank_checkpoints(single_process(), local);
  EXPECT_EQ(alone.tensors().size(), 1u);
  EXPECT_EQ(checkpoint_ranks(alone), 1);
}

}  // namespace
}  // namespace mpyr::nn
