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
inline double load_lane(const double* p, double*) { return *p; }
inline FloatPack load_lane(const float* p, FloatPack*) { return FloatPack(p, stdx::vector_aligned); }

template <class L>
inline L load(const RealOf<L>* p) {
  return load_lane(p, static_cast<L*>(nullptr));
}
inline void store(double v, double* p) { *p = v; }
inline void store(const FloatPack& v, float* p) { v.copy_to(p, stdx::vector_aligned); }

// ---- element-wise helpers, identical names for both lane types ----
inline double select(bool m, double a, double b) { return m ? a : b; }
inline FloatPack select(const FloatPack::mask_type& m, const FloatPack& a, const FloatPack& b) {
  FloatPack r = b;
  stdx::where(m, r) = a;
  return r;
}

inline double lane_sqrt(double x) { return std::sqrt(x); }
inline FloatPack lane_sqrt(const FloatPack& x) { return stdx::sqrt(x); }
inline double lane_sin(double x) { return std::sin(x); }
inline FloatPack lane_sin(const FloatPack& x) { return stdx::sin(x); }
inline double lane_cos(double x) { return std::cos(x); }
inline FloatPack lane_cos(const FloatPack& x) { return stdx::cos(x); }
inline double lane_abs(double x) { return std::fabs(x); }
inline FloatPack lane_abs(const FloatPack& x) { return stdx::abs(x); }
inline double lane_min(double a, double b) { return a < b ? a : b; }
inline FloatPack lane_min(const FloatPack& a, const FloatPack& b) { return stdx::min(a, b); }
inline double lane_max(double a, double b) { return a > b ? a : b; }
inline FloatPack lane_max(const FloatPack& a, const FloatPack& b) { return stdx::max(a, b); }
inline double clamp(double x, double lo, double hi) { return lane_min(lane_max(x, lo), hi); }
inline FloatPack clamp(const FloatPack& x, const FloatPack& lo, const FloatPack& hi) {
  return lane_min(lane_max(x, lo), hi);
}
inline bool any_of(bool m) { return m; }
inline bool any_of(const FloatPack::mask_type& m) { return stdx::any_of(m); }
inline bool all_of(bool m) { return m; }
inline bool all_of(const FloatPack::mask_type& m) { return stdx::all_of(m); }

// True where x is finite (not NaN, not +-inf): x - x is 0 only for finite x.
inline bool is_finite(double x) { return (x - x) == 0.0; }
inline FloatPack::mask_type is_finite(const FloatPack& x) { return (x - x) == FloatPack(0.0f); }

// Broadcast a scalar parameter to a lane.
template <class L>
inline L splat(double value) {
  return L(static_cast<RealOf<L>>(value));
}

// Lane element access (for scalar fallbacks such as FCL calls and for tests).
inline double lane_get(double v, int) { return v; }
inline float lane_get(const FloatPack& v, int i) { return v[i]; }
inline void lane_set(double& v, int, double x) { v = x; }
inline void lane_set(FloatPack& v, int i, double x) { v[i] = static_cast<float>(x); }
inline bool mask_get(bool m, int) { return m; }
inline bool mask_get(const FloatPack::mask_type& m, int i) { return m[i]; }

}  // namespace mpyr::engine
