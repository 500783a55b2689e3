// exp that GCC can vectorise: libm's expf is a scalar call per element, which would cost as much
// as the GEMM it follows. float gets a Cephes-style polynomial (about 2 ulp); double, used only
// by the gradient-check reference path, keeps std::exp.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace mpyr::nn {

inline float exp_fast(float x) {
  // Outside this range expf overflows to inf or underflows to 0; clamping gives the same limits
  // without the integer exponent wrapping around.
  x = x < -87.0f ? -87.0f : (x > 88.0f ? 88.0f : x);
  // Adding 1.5 * 2^23 rounds x / ln2 to the nearest integer and leaves it in the low mantissa
  // bits; unlike floor and float-to-int conversion this vectorises without -fno-trapping-math.
  constexpr float kRoundMagic = 12582912.0f;
  const float shifted = x * 1.44269504088896341f + kRoundMagic;
  const float n = shifted - kRoundMagic;
  // Cody-Waite split of ln 2 keeps r exact enough for a 7th-order polynomial.
  float r = x - n * 0.693359375f;
  r = r - n * -2.12194440e-4f;
  float p = 1.9875691500e-4f;
  p = p * r + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  p = p * r * r + r + 1.0f;
  const int32_t exponent = std::bit_cast<int32_t>(shifted) - std::bit_cast<int32_t>(kRoundMagic);
  return p * std::bit_cast<float>((exponent + 127) << 23);
}

inline double exp_fast(double x) { return std::exp(x); }

}  // namespace mpyr::nn
