// Wall-clock seconds since a steady-clock time point: the one helper the environments, the run
// loop, the learners and the benchmarks time their parts with.
#pragma once

#include <chrono>

namespace mpyr::rl {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace mpyr::rl
