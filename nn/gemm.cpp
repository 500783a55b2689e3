// Dispatch of nn::gemm to the selected backend, and the thread count every backend follows.
//
// Threads never change a float result: the backends' own threading decides reduction orders by
// thread count (oneDNN's sgemm splits the weight gradient's batch reduction over its threads),
// so nn::gemm cuts C into row parts whose size depends on the shape alone and computes each
// part with one backend thread, the parts spread over nn's threads. A deep reduction over batch
// rows (op(A) = A^T, the weight gradient) is also cut into fixed slices whose partial products
// C sums in slice order: parts of one slice share a slice of B small enough to stay in cache.
#include "nn/gemm.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <initializer_list>
#include <vector>

#include "nn/gemm_internal.hpp"

#ifndef MPYR_NN_DEFAULT_GEMM
#define MPYR_NN_DEFAULT_GEMM "onednn"
#endif

namespace mpyr::nn {
namespace {

constexpr std::array kBackends{
    GemmBackend{"eigen", detail::eigen_sgemm},
#ifdef MPYR_NN_HAVE_OPENBLAS
    GemmBackend{"openblas", detail::openblas_sgemm},
#endif
#ifdef MPYR_NN_HAVE_BLIS
    GemmBackend{"blis", detail::blis_sgemm},
#endif
#ifdef MPYR_NN_HAVE_ONEDNN
    GemmBackend{"onednn", detail::onednn_sgemm},
#endif
};

const GemmBackend* find_backend(std::string_view name) {
  for (const GemmBackend& backend : kBackends) {
    if (backend.name == name) return &backend;
  }
  return nullptr;
}

// $MPYR_NN_GEMM, else the configured backend, else the next fastest one this build has (order
// of docs/nn.md). The variable lets a run on a loaded or different machine pick another one.
const GemmBackend* default_backend() {
  const char* from_environment = std::getenv("MPYR_NN_GEMM");
  for (std::string_view name : {std::string_view(from_environment ? from_environment : ""),
                                std::string_view(MPYR_NN_DEFAULT_GEMM), std::string_view("onednn"),
                                std::string_view("openblas")}) {
    if (const GemmBackend* backend = find_backend(name)) return backend;
  }
  return &kBackends[0];
}

std::atomic<const GemmBackend*> active_backend{default_backend()};
std::atomic<int> thread_count{1};

// Runs once at load so a program that never calls set_num_threads still gets one predictable
// count everywhere (OpenBLAS and BLIS otherwise pick their own from the core count).
const bool threads_initialised = [] {
  set_num_threads(1);
  return true;
}();

// The backends' own thread pools stay at one thread: nn::gemm spreads its parts over nn's
// threads itself (Eigen runs a call inside a parallel region on the calling thread anyway).
void single_thread_backends() {
  detail::eigen_set_threads(1);
#ifdef MPYR_NN_HAVE_OPENBLAS
  detail::openblas_set_threads(1);
#endif
#ifdef MPYR_NN_HAVE_BLIS
  detail::blis_set_threads(1);
#endif
}

// Rows of C per part: about kTargetParts parts (enough for the threads of the machines nn runs
// on), at least kMinRows so a part still feeds a GEMM kernel, at most kMaxRows.
constexpr int kTargetParts = 16, kMinRows = 16, kMaxRows = 512;
// Below this many multiply-adds one thread is faster than waking a team.
constexpr double kParallelFlops = 1 << 18;

// ceil(m / parts) rounded up to a multiple of kMinRows, at least kMinRows.
int rows_for_parts(int m, int parts) {
  const int rows = (m + parts - 1) / parts;
  return std::max(kMinRows, (rows + kMinRows - 1) / kMinRows * kMinRows);
}

// Row-wise GEMMs (op(A) = A: forward and input gradient, rows are batch rows) pack all of B for
// every part, which for the large networks' weights (2048 x 3096) costs as much as a small part's
// product: their parts have at least kRowwiseMinRows rows.
constexpr int kRowwiseMinRows = 256;

int rows_per_part(int m, Trans trans_a) {
  const int rows = std::min(rows_for_parts(m, kTargetParts), kMaxRows);
  return trans_a == Trans::No ? std::max(rows, kRowwiseMinRows) : rows;
}

// Depth of a reduction slice when op(A) = A^T: a slice of the teacher's dY (1024 x 256 floats,
// 1 MB) stays in a core's L2 while its row parts read it.
constexpr int kSliceDepth = 1024;

// C = alpha A^T op(B) + beta C for k > kSliceDepth: partial products of the slices, then their
// sum in slice order.
void gemm_sliced(SgemmFn sgemm, int threads, Trans trans_b, int m, int n, int k, float alpha, const float* a,
                 int lda, const float* b, int ldb, float beta, float* c, int ldc) {
  const int slices = (k + kSliceDepth - 1) / kSliceDepth;
  // about kTargetParts tasks in all: fewer, larger row parts per slice, as each part packs the
  // slice of B again
  const int part_rows = rows_for_parts(m, std::max(1, kTargetParts / slices));
  const int parts = (m + part_rows - 1) / part_rows;
  const auto mn = static_cast<std::ptrdiff_t>(m) * n;
  thread_local std::vector<float> scratch;  // per calling thread; grows once, then reused
  if (scratch.size() < static_cast<size_t>(slices * mn)) scratch.resize(static_cast<size_t>(slices * mn));
  float* partials = scratch.data();
  const int tasks = slices * parts;
#pragma omp parallel for num_threads(std::min(threads, tasks)) schedule(static) if (threads > 1)
  for (int task = 0; task < tasks; ++task) {
    if (omp_get_max_threads() != 1) omp_set_num_threads(1);
    const int slice = task / parts, part = task % parts;
    const int row0 = part * part_rows, rows = std::min(part_rows, m - row0);
    const int k0 = slice * kSliceDepth, depth = std::min(kSliceDepth, k - k0);
    const float* b_slice = trans_b == Trans::Yes ? b + k0 : b + static_cast<std::ptrdiff_t>(k0) * ldb;
    sgemm(Trans::Yes, trans_b, rows, n, depth, 1.0f, a + static_cast<std::ptrdiff_t>(k0) * lda + row0, lda, b_slice,
          ldb, 0.0f, partials + slice * mn + static_cast<std::ptrdiff_t>(row0) * n, n);
  }
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1 && mn * slices > 65536)
  for (int i = 0; i < m; ++i) {
    float* row = c + static_cast<std::ptrdiff_t>(i) * ldc;
    for (int j = 0; j < n; ++j) {
      float sum = partials[static_cast<std::ptrdiff_t>(i) * n + j];
      for (int s = 1; s < slices; ++s) sum += partials[s * mn + static_cast<std::ptrdiff_t>(i) * n + j];
      row[j] = beta == 0.0f ? alpha * sum : alpha * sum + beta * row[j];  // beta 0 never reads C
    }
  }
}

}  // namespace

void gemm(Trans trans_a, Trans trans_b, int m, int n, int k, float alpha, const float* a, int lda,
          const float* b, int ldb, float beta, float* c, int ldc) {
  const SgemmFn sgemm = active_backend.load(std::memory_order_relaxed)->sgemm;
  const int threads = thread_count.load(std::memory_order_relaxed);
  if (trans_a == Trans::Yes && k > kSliceDepth && m > 0 && n > 0) {
    gemm_sliced(sgemm, threads, trans_b, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
    return;
  }
  const int part_rows = rows_per_part(m, trans_a);
  const int parts = (m + part_rows - 1) / part_rows;
  const double flops = static_cast<double>(m) * n * k;
  const int team = std::min(threads, parts);
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1 && flops >= kParallelFlops)
  for (int part = 0; part < parts; ++part) {
    // One backend thread per part, inside the team or not: the part's bits follow its shape.
    if (omp_get_max_threads() != 1) omp_set_num_threads(1);
    const int row0 = part * part_rows, rows = std::min(part_rows, m - row0);
    const float* a_part = trans_a == Trans::Yes ? a + row0 : a + static_cast<ptrdiff_t>(row0) * lda;
    sgemm(trans_a, trans_b, rows, n, k, alpha, a_part, lda, b, ldb, beta,
          c + static_cast<ptrdiff_t>(row0) * ldc, ldc);
  }
}

void gemm(Trans trans_a, Trans trans_b, int m, int n, int k, double alpha, const double* a, int lda,
          const double* b, int ldb, double beta, double* c, int ldc) {
  detail::eigen_dgemm(trans_a, trans_b, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}

std::span<const GemmBackend> gemm_backends() { return kBackends; }

const GemmBackend& gemm_backend() { return *active_backend.load(); }

bool set_gemm_backend(std::string_view name) {
  const GemmBackend* backend = find_backend(name);
  if (backend == nullptr) return false;
  active_backend.store(backend);
  return true;
}

void set_num_threads(int threads) {
  if (threads < 1) threads = 1;
  (void)threads_initialised;
  thread_count.store(threads);
  omp_set_num_threads(threads);
  single_thread_backends();
}

int num_threads() { return thread_count.load(); }

}  // namespace mpyr::nn
