// The single-process communicator: collectives of one rank are copies.
#include "nn/communicator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mpyr::nn {
namespace {

template <class T>
void copy_checked(std::span<const T> local, std::span<T> all, const char* what) {
  if (all.size() != local.size())
    throw std::invalid_argument(std::string("SingleProcess::") + what + ": " +
                                std::to_string(local.size()) + " values into room for " +
                                std::to_string(all.size()));
  std::copy(local.begin(), local.end(), all.begin());
}

}  // namespace

void SingleProcess::all_gather(std::span<const double> local, std::span<double> all) {
  copy_checked(local, all, "all_gather");
}

void SingleProcess::all_gather(std::span<const float> local, std::span<float> all) {
  copy_checked(local, all, "all_gather");
}

void SingleProcess::all_gather_varying(std::span<const float> local,
                                       std::span<const int64_t> counts, std::span<float> all) {
  if (counts.size() != 1 || counts[0] != static_cast<int64_t>(local.size()))
    throw std::invalid_argument("SingleProcess::all_gather_varying: counts do not match the input");
  copy_checked(local, all, "all_gather_varying");
}

std::vector<std::vector<std::byte>> SingleProcess::gather(std::span<const std::byte> bytes, int) {
  return {std::vector<std::byte>(bytes.begin(), bytes.end())};
}

Communicator& single_process() {
  static SingleProcess instance;
  return instance;
}

}  // namespace mpyr::nn
