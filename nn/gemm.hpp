// The one GEMM entry point of nn/: row-major C = alpha * op(A) * op(B) + beta * C.
// float goes to the backend measured fastest on this machine (docs/nn.md); double is the
// reference path used by the finite-difference gradient checks.
#pragma once

#include <span>
#include <string_view>

namespace mpyr::nn {

enum class Trans : bool { No = false, Yes = true };

// op(A) is m x k, op(B) is k x n, C is m x n; lda/ldb/ldc are row strides of the stored arrays.
void gemm(Trans trans_a, Trans trans_b, int m, int n, int k, float alpha, const float* a, int lda,
          const float* b, int ldb, float beta, float* c, int ldc);
void gemm(Trans trans_a, Trans trans_b, int m, int n, int k, double alpha, const double* a, int lda,
          const double* b, int ldb, double beta, double* c, int ldc);

using SgemmFn = void (*)(Trans, Trans, int, int, int, float, const float*, int, const float*, int,
                         float, float*, int);

struct GemmBackend {
  std::string_view name;
  SgemmFn sgemm;
};

// Every backend compiled into this build (Eigen always; OpenBLAS, BLIS, oneDNN when found).
std::span<const GemmBackend> gemm_backends();
// The backend gemm(float) uses now; the default is the measured winner.
const GemmBackend& gemm_backend();
// For benchmarks that compare backends; returns false for an unknown name.
bool set_gemm_backend(std::string_view name);

// Threads used by GEMM and by nn's element-wise loops (OpenMP, OpenBLAS, BLIS all follow it).
void set_num_threads(int threads);
int num_threads();

}  // namespace mpyr::nn
