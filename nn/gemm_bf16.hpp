// Reduced-precision GEMM: bfloat16 operands, fp32 accumulation and output, through oneDNN's
// matmul primitive (AMX on Sapphire Rapids and later, AVX512-BF16 before). The opt-in mode of
// Mlp (MatmulPrecision::BF16, docs/nn.md) is built on it; nn::gemm stays the fp32 entry point.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "nn/gemm.hpp"

namespace mpyr::nn {

enum class MatmulPrecision { F32, BF16 };

// A bfloat16 value as its raw bits: the upper 16 bits of the IEEE binary32 it rounds from.
using bf16 = uint16_t;

// Round to nearest even, as VCVTNEPS2BF16 does: denormal inputs become signed zeros, NaNs stay
// (quiet) NaNs. The array conversion below gives exactly these bits on every code path.
inline bf16 float_to_bf16(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  if ((bits & 0x7f800000u) == 0) bits &= 0x80000000u;
  if ((bits & 0x7fffffffu) > 0x7f800000u) return static_cast<bf16>((bits >> 16) | 0x40u);
  bits += 0x7fffu + ((bits >> 16) & 1u);
  return static_cast<bf16>(bits >> 16);
}
inline float bf16_to_float(bf16 value) {
  const uint32_t bits = static_cast<uint32_t>(value) << 16;
  float result;
  std::memcpy(&result, &bits, sizeof result);
  return result;
}

// dst[i] = float_to_bf16(src[i]); to_bf16 splits large arrays over nn::num_threads() threads,
// to_bf16_serial is for loops that are already parallel.
void to_bf16(const float* src, bf16* dst, int64_t count);
void to_bf16_serial(const float* src, bf16* dst, int64_t count);

// True when oneDNN is compiled in and has a native bf16 matmul kernel for this CPU (AMX or
// AVX512-BF16); gemm_bf16 throws std::runtime_error otherwise.
bool bf16_gemm_available();
// oneDNN's implementation name for a large bf16 GEMM, e.g. "brg:avx512_core_amx_bf16"; empty
// when unavailable.
std::string bf16_gemm_implementation();

// Row-major C = op(A) op(B) (accumulate = false) or C += op(A) op(B) (accumulate = true), with
// A, B in bf16 and C in fp32; op(A) is m x k, op(B) is k x n, lda/ldb/ldc are row strides of the
// stored arrays, as for nn::gemm. Deterministic: each row of C depends only on its row of op(A)
// and on op(B), never on m, on the other rows or on nn::num_threads() (threads split the rows of
// C; every part runs a one-thread oneDNN primitive with the whole reduction in order).
void gemm_bf16(Trans trans_a, Trans trans_b, int m, int n, int k, const bf16* a, int lda,
               const bf16* b, int ldb, bool accumulate, float* c, int ldc);

}  // namespace mpyr::nn
