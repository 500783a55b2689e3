// Prints one FNV-1a 64 hash (16 hex digits) over the names, shapes and bytes of a checkpoint's
// tensors, for the portable build's golden training hashes (portable_golden_check.cmake):
//   checkpoint_hash FILE [--skip PREFIX]...
// Tensors whose names start with a --skip prefix (e.g. run.totals, which holds wall time) are left
// out. Exits 2 on bad usage, 1 when the checkpoint cannot be read.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "nn/checkpoint.hpp"

namespace {

std::uint64_t mix(std::uint64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc % 2 != 0) {
    std::fprintf(stderr, "usage: checkpoint_hash FILE [--skip PREFIX]...\n");
    return 2;
  }
  std::vector<std::string> skips;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) != "--skip") {
      std::fprintf(stderr, "checkpoint_hash: unknown option %s\n", argv[i]);
      return 2;
    }
    skips.emplace_back(argv[i + 1]);
  }
  try {
    const mpyr::nn::Checkpoint checkpoint = mpyr::nn::Checkpoint::load(argv[1]);
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const mpyr::nn::CheckpointTensor& tensor : checkpoint.tensors()) {
      bool skipped = false;
      for (const std::string& prefix : skips) skipped = skipped || tensor.name.rfind(prefix, 0) == 0;
      if (skipped) continue;
      hash = mix(hash, tensor.name.data(), tensor.name.size());
      hash = mix(hash, tensor.shape.data(), tensor.shape.size() * sizeof(std::int64_t));
      hash = mix(hash, tensor.bytes.data(), tensor.bytes.size());
    }
    std::printf("%016llx\n", static_cast<unsigned long long>(hash));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "checkpoint_hash: %s\n", error.what());
    return 1;
  }
  return 0;
}
