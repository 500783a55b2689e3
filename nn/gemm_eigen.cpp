// Eigen GEMM backend: always available, and the double-precision path for gradient checks.
// Eigen parallelises its products with OpenMP when the library is compiled with it.
#include <Eigen/Core>

#include "nn/gemm_internal.hpp"

namespace mpyr::nn::detail {
namespace {

template <class T>
using RowMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <class T>
using ConstMap = Eigen::Map<const RowMatrix<T>, Eigen::Unaligned, Eigen::OuterStride<>>;
template <class T>
using MutableMap = Eigen::Map<RowMatrix<T>, Eigen::Unaligned, Eigen::OuterStride<>>;

template <class T, class OpA, class OpB>
void multiply(const OpA& op_a, const OpB& op_b, T alpha, T beta, MutableMap<T>& c) {
  // beta == 0 must not read C: workspaces start uninitialised and may hold NaN.
  if (beta == T(0)) {
    c.noalias() = alpha * (op_a * op_b);
  } else {
    if (beta != T(1)) c *= beta;
    c.noalias() += alpha * (op_a * op_b);
  }
}

template <class T>
void eigen_gemm_impl(Trans trans_a, Trans trans_b, int m, int n, int k, T alpha, const T* a,
                     int lda, const T* b, int ldb, T beta, T* c, int ldc) {
  if (m == 0 || n == 0) return;
#ifdef MPYR_PORTABLE
  // Eigen sizes its GEMM blocks from the cache sizes it reads from CPUID, and the blocking sets the
  // order of the k sums: fixed sizes keep the results the same on every machine (a portable build).
  static const bool cache_sizes_pinned = [] {
    Eigen::setCpuCacheSizes(32 * 1024, 1024 * 1024, 32 * 1024 * 1024);
    return true;
  }();
  (void)cache_sizes_pinned;
#endif
  MutableMap<T> c_map(c, m, n, Eigen::OuterStride<>(ldc));
  const int a_rows = trans_a == Trans::Yes ? k : m;
  const int a_cols = trans_a == Trans::Yes ? m : k;
  const int b_rows = trans_b == Trans::Yes ? n : k;
  const int b_cols = trans_b == Trans::Yes ? k : n;
  ConstMap<T> a_map(a, a_rows, a_cols, Eigen::OuterStride<>(lda));
  ConstMap<T> b_map(b, b_rows, b_cols, Eigen::OuterStride<>(ldb));
  if (trans_a == Trans::No && trans_b == Trans::No) multiply(a_map, b_map, alpha, beta, c_map);
  if (trans_a == Trans::No && trans_b == Trans::Yes)
    multiply(a_map, b_map.transpose(), alpha, beta, c_map);
  if (trans_a == Trans::Yes && trans_b == Trans::No)
    multiply(a_map.transpose(), b_map, alpha, beta, c_map);
  if (trans_a == Trans::Yes && trans_b == Trans::Yes)
    multiply(a_map.transpose(), b_map.transpose(), alpha, beta, c_map);
}

}  // namespace

void eigen_sgemm(Trans trans_a, Trans trans_b, int m, int n, int k, float alpha, const float* a,
                 int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  eigen_gemm_impl(trans_a, trans_b, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}

void eigen_dgemm(Trans trans_a, Trans trans_b, int m, int n, int k, double alpha, const double* a,
                 int lda, const double* b, int ldb, double beta, double* c, int ldc) {
  eigen_gemm_impl(trans_a, trans_b, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}

void eigen_set_threads(int threads) { Eigen::setNbThreads(threads); }

}  // namespace mpyr::nn::detail
