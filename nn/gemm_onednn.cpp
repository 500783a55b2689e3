// oneDNN GEMM backend (dnnl_sgemm is row-major); it threads through the OpenMP runtime.
#include <oneapi/dnnl/dnnl.h>

#include <stdexcept>

#include "nn/gemm_internal.hpp"

namespace mpyr::nn::detail {

void onednn_sgemm(Trans trans_a, Trans trans_b, int m, int n, int k, float alpha, const float* a,
                  int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  if (m == 0 || n == 0) return;
  const dnnl_status_t status =
      dnnl_sgemm(trans_a == Trans::Yes ? 'T' : 'N', trans_b == Trans::Yes ? 'T' : 'N', m, n, k,
                 alpha, a, lda, b, ldb, beta, c, ldc);
  if (status != dnnl_success)
    throw std::runtime_error("oneDNN sgemm failed with status " +
                             std::to_string(static_cast<int>(status)));
}

}  // namespace mpyr::nn::detail
