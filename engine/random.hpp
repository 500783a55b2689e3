// Counter-based random numbers: every draw is a pure function of (seed, env, step, index), so an
// environment's random stream does not depend on batch size, thread count or call order.
#pragma once

#include <cmath>
#include <cstdint>

namespace mpyr::engine {

// SplitMix64 finaliser: a bijective 64-bit mixer with full avalanche.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::uint64_t random_bits(std::uint64_t seed, std::uint64_t env, std::uint64_t step, std::uint64_t index) {
  return mix64(mix64(mix64(mix64(seed) ^ env) ^ step) ^ index);
}

// Uniform in (0, 1): 53 random bits, never exactly 0.
inline double random_uniform(std::uint64_t seed, std::uint64_t env, std::uint64_t step, std::uint64_t index) {
  return (static_cast<double>(random_bits(seed, env, step, index) >> 11) + 0.5) * 0x1.0p-53;
}

// Standard normal by Box-Muller from two counter-derived uniforms.
inline double random_normal(std::uint64_t seed, std::uint64_t env, std::uint64_t step, std::uint64_t index) {
  const double u1 = random_uniform(seed, env, step, 2 * index);
  const double u2 = random_uniform(seed, env, step, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace mpyr::engine
