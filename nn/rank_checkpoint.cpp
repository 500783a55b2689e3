// Merging the ranks' checkpoints on root, and each rank's view of the merged file.
#include "nn/rank_checkpoint.hpp"

#include <span>

namespace mpyr::nn {
namespace {

constexpr const char* kRanks = "parallel.ranks";

bool same_tensor(const CheckpointTensor& a, const CheckpointTensor& b) {
  return a.dtype == b.dtype && a.shape == b.shape && a.bytes == b.bytes;
}

}  // namespace

std::string rank_tensor_name(int rank, const std::string& name) {
  return "rank" + std::to_string(rank) + "/" + name;
}

int checkpoint_ranks(const Checkpoint& checkpoint) {
  if (!checkpoint.contains(kRanks)) return 1;
  double ranks = 0.0;
  checkpoint.get(kRanks, {1}, std::span<double>(&ranks, 1));
  return static_cast<int>(ranks);
}

Checkpoint gather_rank_checkpoints(Communicator& communicator, const Checkpoint& local) {
  if (communicator.size() == 1) return local;
  const std::vector<std::vector<std::byte>> parts = communicator.gather(local.to_bytes(), 0);
  if (!communicator.is_root()) return {};
  Checkpoint merged = local;
  for (size_t r = 1; r < parts.size(); ++r) {
    const int rank = static_cast<int>(r);
    const Checkpoint other = Checkpoint::from_bytes(parts[r], "<rank " + std::to_string(r) + ">");
    for (const CheckpointTensor& tensor : other.tensors()) {
      if (local.contains(tensor.name) && same_tensor(local.at(tensor.name), tensor)) continue;
      CheckpointTensor renamed = tensor;
      renamed.name = rank_tensor_name(rank, tensor.name);
      merged.put_tensor(renamed);
    }
  }
  const double ranks = communicator.size();
  merged.put(kRanks, {1}, std::span<const double>(&ranks, 1));
  return merged;
}

Checkpoint rank_checkpoint(const Checkpoint& merged, int rank, int ranks) {
  const int written = checkpoint_ranks(merged);
  if (written != ranks)
    throw CheckpointError("checkpoint " + merged.source() + " was written by a run of " +
                          std::to_string(written) + " rank(s); resume it with " +
                          (written == 1 ? std::string("one process (no mpirun, or mpirun -np 1)")
                                        : "mpirun -np " + std::to_string(written)) +
                          ", not " + std::to_string(ranks));
  if (ranks == 1) return merged;
  const std::string own = "rank" + std::to_string(rank) + "/";
  Checkpoint view;
  for (const CheckpointTensor& tensor : merged.tensors()) {
    if (tensor.name.rfind("rank", 0) == 0 && tensor.name.find('/') != std::string::npos) {
      if (tensor.name.rfind(own, 0) != 0) continue;  // another rank's
      CheckpointTensor renamed = tensor;
      renamed.name = tensor.name.substr(own.size());
      view.put_tensor(renamed);
    } else if (!view.contains(tensor.name)) {
      view.put_tensor(tensor);
    }
  }
  return view;
}

}  // namespace mpyr::nn
