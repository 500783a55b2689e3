// BLIS GEMM backend through its typed API, which takes general row and column strides; its own
// names (bli_*) keep it apart from OpenBLAS's cblas_* symbols in the same process.
#include <blis.h>

#include "nn/gemm_internal.hpp"

namespace mpyr::nn::detail {

void blis_sgemm(Trans trans_a, Trans trans_b, int m, int n, int k, float alpha, const float* a,
                int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  if (m == 0 || n == 0) return;
  // BLIS's typed API is not const-correct; it only reads A and B.
  bli_sgemm(trans_a == Trans::Yes ? BLIS_TRANSPOSE : BLIS_NO_TRANSPOSE,
            trans_b == Trans::Yes ? BLIS_TRANSPOSE : BLIS_NO_TRANSPOSE, m, n, k, &alpha,
            const_cast<float*>(a), lda, 1, const_cast<float*>(b), ldb, 1, &beta, c, ldc, 1);
}

void blis_set_threads(int threads) { bli_thread_set_num_threads(threads); }

}  // namespace mpyr::nn::detail
