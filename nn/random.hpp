// Counter-based random numbers: value i of stream (seed, stream) is a pure hash of the three,
// so results do not depend on call order across environments or threads.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace mpyr::nn {

// SplitMix64 finaliser: a bijective 64-bit mix with good avalanche, enough for init and sampling.
constexpr uint64_t mix64(uint64_t value) {
  value += 0x9E3779B97F4A7C15ull;
  value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
  value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
  return value ^ (value >> 31);
}

// The stream id of one purpose at two counters (e.g. iteration and step), so that no draw of a
// run depends on another.
constexpr uint64_t stream_key(uint64_t purpose, uint64_t a, uint64_t b) {
  return mix64(mix64(mix64(purpose) ^ a) ^ b);
}

class Random {
 public:
  explicit Random(uint64_t seed, uint64_t stream = 0) : key_(mix64(seed ^ mix64(stream))) {}

  uint64_t next_u64() { return mix64(key_ + 0x632BE59BD9B4E019ull * ++counter_); }
  // [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  // Standard normal by Box-Muller; both outputs of a pair are used.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // 1 - uniform() lies in (0, 1], so the log is finite.
    const double radius = std::sqrt(-2.0 * std::log(1.0 - uniform()));
    const double angle = 2.0 * std::numbers::pi * uniform();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }
  // Skips `count` draws of next_u64() / uniform() (not a pending normal's spare): a rank of a
  // data-parallel run starts where the rows of the ranks before it end.
  void discard(uint64_t count) { counter_ += count; }
  // Skips `count` draws of normal(), spare included: afterwards normal() returns what the
  // (count + 1)-th call would have.
  void discard_normals(uint64_t count) {
    if (count == 0) return;
    if (has_spare_) {
      has_spare_ = false;
      --count;
    }
    counter_ += 2 * (count / 2);  // each pair of normals takes two uniforms
    if (count % 2 == 1) normal();
  }

 private:
  uint64_t key_;
  uint64_t counter_ = 0;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace mpyr::nn
