// Lane types: every physics stage is written once over a lane type L and instantiated for
// FloatPack (a SIMD register of floats, one environment per element: the fast path) and for
// double (one environment at a time: the reference path validated against MuJoCo).
// See docs/simd.md for why std::experimental::simd.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
// GCC 12 reports false "uninitialized" warnings inside its own AVX-512 intrinsics (the
// _mm512_undefined_* idiom) once they are inlined; the state below applies to those header lines.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#include <experimental/simd>
#pragma GCC diagnostic pop

// Lane helpers are tiny and sit in every inner loop: force inlining (GCC otherwise keeps some
// out of line in large translation units, and refuses to inline stdx::min/max across its
// optimize attribute).
#define MPYR_LANE_INLINE inline __attribute__((always_inline))

namespace mpyr::engine {

namespace stdx = std::experimental;

using FloatPack = stdx::native_simd<float>;
using IntPack = stdx::rebind_simd_t<std::int32_t, FloatPack>;

template <class L>
struct LaneTraits;

template <>
struct LaneTraits<double> {
  using Real = double;   // storage type of the batch arrays
  using Mask = bool;
  using Int = std::int32_t;
  static constexpr int width = 1;
};

template <>
struct LaneTraits<FloatPack> {
  using Real = float;
  using Mask = FloatPack::mask_type;
  using Int = IntPack;
  static constexpr int width = static_cast<int>(FloatPack::size());
};

template <class L>
using RealOf = typename LaneTraits<L>::Real;
template <class L>
using MaskOf = typename LaneTraits<L>::Mask;
template <class L>
inline constexpr int lane_width = LaneTraits<L>::width;

// ---- loads and stores from SoA arrays (pointer to the first environment of the block) ----
MPYR_LANE_INLINE double load_lane(const double* p, double*) { return *p; }
MPYR_LANE_INLINE FloatPack load_lane(const float* p, FloatPack*) { return FloatPack(p, stdx::vector_aligned); }

template <class L>
MPYR_LANE_INLINE L load(const RealOf<L>* p) {
  return load_lane(p, static_cast<L*>(nullptr));
}
MPYR_LANE_INLINE void store(double v, double* p) { *p = v; }
MPYR_LANE_INLINE void store(const FloatPack& v, float* p) { v.copy_to(p, stdx::vector_aligned); }

// ---- element-wise helpers, identical names for both lane types ----
MPYR_LANE_INLINE double select(bool m, double a, double b) { return m ? a : b; }
MPYR_LANE_INLINE FloatPack select(const FloatPack::mask_type& m, const FloatPack& a, const FloatPack& b) {
  FloatPack r = b;
  stdx::where(m, r) = a;
  return r;
}

MPYR_LANE_INLINE double lane_sqrt(double x) { return std::sqrt(x); }
MPYR_LANE_INLINE FloatPack lane_sqrt(const FloatPack& x) { return stdx::sqrt(x); }
MPYR_LANE_INLINE double lane_sin(double x) { return std::sin(x); }
MPYR_LANE_INLINE FloatPack lane_sin(const FloatPack& x) { return stdx::sin(x); }
MPYR_LANE_INLINE double lane_cos(double x) { return std::cos(x); }
MPYR_LANE_INLINE FloatPack lane_cos(const FloatPack& x) { return stdx::cos(x); }
MPYR_LANE_INLINE double lane_abs(double x) { return std::fabs(x); }
MPYR_LANE_INLINE FloatPack lane_abs(const FloatPack& x) { return stdx::abs(x); }
MPYR_LANE_INLINE double lane_min(double a, double b) { return a < b ? a : b; }
MPYR_LANE_INLINE FloatPack lane_min(const FloatPack& a, const FloatPack& b) { return select(b < a, b, a); }
MPYR_LANE_INLINE double lane_max(double a, double b) { return a > b ? a : b; }
MPYR_LANE_INLINE FloatPack lane_max(const FloatPack& a, const FloatPack& b) { return select(a < b, b, a); }
MPYR_LANE_INLINE double clamp(double x, double lo, double hi) { return lane_min(lane_max(x, lo), hi); }
MPYR_LANE_INLINE FloatPack clamp(const FloatPack& x, const FloatPack& lo, const FloatPack& hi) {
  return lane_min(lane_max(x, lo), hi);
}
MPYR_LANE_INLINE bool any_of(bool m) { return m; }
MPYR_LANE_INLINE bool any_of(const FloatPack::mask_type& m) { return stdx::any_of(m); }
MPYR_LANE_INLINE bool all_of(bool m) { return m; }
MPYR_LANE_INLINE bool all_of(const FloatPack::mask_type& m) { return stdx::all_of(m); }

// True where x is finite (not NaN, not +-inf): x - x is 0 only for finite x.
MPYR_LANE_INLINE bool is_finite(double x) { return (x - x) == 0.0; }
MPYR_LANE_INLINE FloatPack::mask_type is_finite(const FloatPack& x) { return (x - x) == FloatPack(0.0f); }

// Broadcast a scalar parameter to a lane.
template <class L>
MPYR_LANE_INLINE L splat(double value) {
  return L(static_cast<RealOf<L>>(value));
}

// Lane element access (for scalar fallbacks such as FCL calls and for tests).
MPYR_LANE_INLINE double lane_get(double v, int) { return v; }
MPYR_LANE_INLINE float lane_get(const FloatPack& v, int i) { return v[i]; }
MPYR_LANE_INLINE void lane_set(double& v, int, double x) { v = x; }
MPYR_LANE_INLINE void lane_set(FloatPack& v, int i, double x) { v[i] = static_cast<float>(x); }
MPYR_LANE_INLINE bool mask_get(bool m, int) { return m; }
MPYR_LANE_INLINE bool mask_get(const FloatPack::mask_type& m, int i) { return m[i]; }

}  // namespace mpyr::engine
