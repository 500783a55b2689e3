// OpenBLAS GEMM backend through its CBLAS interface (row-major directly supported).
#include <cblas-openblas.h>

#include "nn/gemm_internal.hpp"

namespace mpyr::nn::detail {

void openblas_sgemm(Trans trans_a, Trans trans_b, int m, int n, int k, float alpha, const float* a,
                    int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  if (m == 0 || n == 0) return;
  cblas_sgemm(CblasRowMajor, trans_a == Trans::Yes ? CblasTrans : CblasNoTrans,
              trans_b == Trans::Yes ? CblasTrans : CblasNoTrans, m, n, k, alpha, a, lda, b, ldb,
              beta, c, ldc);
}

void openblas_set_threads(int threads) { openblas_set_num_threads(threads); }

}  // namespace mpyr::nn::detail
