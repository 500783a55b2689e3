// bf16 GEMM through oneDNN matmul primitives, with the determinism nn promises (docs/nn.md).
// oneDNN 2.6.3 alone does not give it; measured on Sapphire Rapids (AMX):
//
// - With several threads it splits the reduction of some shapes over them (the weight gradient
//   dW = X^T dY, k = batch), so the summation order follows the thread count. Here every
//   primitive is created for one thread and nn's OpenMP loop splits the rows of C into parts.
// - Even on one thread, a reduction deeper than about 1024 is blocked according to the row
//   count, so a row's result depends on how many rows are computed with it. Row-wise GEMMs
//   (op(A) = A: forward and input gradient, where rows are batch rows) are therefore cut into
//   reduction slices of at most kMaxDepth, summed into C in order; for dW (op(A) = A^T, rows are
//   input features) the parts have a fixed size whatever the thread count.
// - Its AMX kernel (brg:avx512_core_amx_bf16) only takes dense operands and is not chosen for a
//   handful of rows (m = 1 for wide outputs, up to 32 for outputs of width 1 or 2); the other
//   kernels round differently. Row-wise parts run on dense copies where needed, and a part
//   whose kernel differs from a full part's is padded with zero rows until it matches.
//
// A row of a row-wise GEMM then depends only on its own row of A and on B, and every result is
// the same for any nn::num_threads().
#include "nn/gemm_bf16.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#if defined(__AVX512BF16__) && defined(__AVX512BW__) && defined(__AVX512VL__)
#include <immintrin.h>
#define MPYR_NN_AVX512_BF16_CONVERT 1
#endif

#ifdef MPYR_NN_HAVE_ONEDNN
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <oneapi/dnnl/dnnl.hpp>
#include <tuple>
#include <vector>

#include "nn/tensor.hpp"
#endif

namespace mpyr::nn {
namespace {

void convert_span(const float* src, bf16* dst, int64_t count) {
#ifdef MPYR_NN_AVX512_BF16_CONVERT
  int64_t i = 0;
  for (; i + 16 <= count; i += 16) {
    const __m256bh packed = _mm512_cvtneps_pbh(_mm512_loadu_ps(src + i));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + i),
                        reinterpret_cast<const __m256i&>(packed));
  }
  if (i < count) {
    const auto mask = static_cast<__mmask16>((1u << (count - i)) - 1u);
    const __m256bh packed = _mm512_cvtneps_pbh(_mm512_maskz_loadu_ps(mask, src + i));
    _mm256_mask_storeu_epi16(dst + i, mask, reinterpret_cast<const __m256i&>(packed));
  }
#else
  for (int64_t i = 0; i < count; ++i) dst[i] = float_to_bf16(src[i]);
#endif
}

}  // namespace

void to_bf16_serial(const float* src, bf16* dst, int64_t count) { convert_span(src, dst, count); }

void to_bf16(const float* src, bf16* dst, int64_t count) {
  constexpr int64_t kChunk = 16384;
  const int64_t chunks = (count + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) if (chunks > 4)
  for (int64_t chunk = 0; chunk < chunks; ++chunk) {
    const int64_t begin = chunk * kChunk;
    convert_span(src + begin, dst + begin, std::min(kChunk, count - begin));
  }
}

#ifdef MPYR_NN_HAVE_ONEDNN
namespace {

// Rows per part for row-wise GEMMs (at most; the thread count decides): big enough that B is
// repacked rarely, and the size whose kernel every smaller part must match.
constexpr int kMaxRows = 1024;
constexpr int kAlign = 32;
// Rows per part when op(A) = A^T, whatever the thread count.
constexpr int kTransposedRows = 256;
// Deepest reduction one row-wise primitive is given: measured on oneDNN 2.6.3 (AMX), up to 1024
// its result for a row does not depend on the row count (for widths 1 to 3096, either layout of
// B); at 2048 it does.
constexpr int kMaxDepth = 1024;

int64_t round_up(int64_t value, int64_t to) { return (value + to - 1) / to * to; }

struct Key {
  bool trans_a, trans_b, accumulate;
  int rows, n, k, lda, ldb, ldc;
  auto tie() const { return std::tie(trans_a, trans_b, accumulate, rows, n, k, lda, ldb, ldc); }
  bool operator<(const Key& other) const { return tie() < other.tie(); }
};

// One primitive for parts of `rows` rows. A copied plan computes copy_rows >= rows rows from
// contiguous per-thread copies of A and C (zero rows below the real ones).
struct Plan {
  dnnl::matmul primitive;
  dnnl::memory::desc a, b, c, scratchpad;
  size_t scratchpad_bytes = 0;
  bool copied = false;
  int copy_rows = 0;
  size_t workspace_bytes() const {
    size_t bytes = static_cast<size_t>(round_up(static_cast<int64_t>(scratchpad_bytes), 64));
    if (copied)
      bytes += static_cast<size_t>(round_up(static_cast<int64_t>(a.get_size()), 64) +
                                   round_up(static_cast<int64_t>(c.get_size()), 64));
    return bytes;
  }
};

struct Context {
  dnnl::engine engine{dnnl::engine::kind::cpu, 0};
  std::mutex mutex;
  std::map<Key, std::shared_ptr<const Plan>> plans;
  std::map<Key, std::string> reference_kernel;  // keyed with rows = kMaxRows, lda = ldc = 0
  std::vector<dnnl::stream> streams;            // per OpenMP thread
  std::vector<AlignedVector<unsigned char>> workspaces;  // per thread: scratchpad, copies
  std::vector<AlignedVector<bf16>> slices;               // per thread: dense copy of A's slice
  AlignedVector<bf16> b_copy;                            // dense copy of B's slices
};

Context& context() {
  static Context* instance = new Context();  // never destroyed: oneDNN may be torn down first
  return *instance;
}

// oneDNN sizes its work partition by omp_get_max_threads() when a primitive is created; the
// primitives here always run on one thread, so they are created as if there were one.
struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
  OneThread(const OneThread&) = delete;
  OneThread& operator=(const OneThread&) = delete;
};

// rows x k op(A), k x n op(B), rows x n C; contiguous: A and C as packed per-thread copies.
dnnl::matmul::primitive_desc make_descriptor(Context& ctx, const Key& key, int rows,
                                             bool contiguous) {
  using dims = dnnl::memory::dims;
  using dt = dnnl::memory::data_type;
  const int64_t lda = contiguous ? (key.trans_a ? rows : key.k) : key.lda;
  const int64_t ldc = contiguous ? key.n : key.ldc;
  const dnnl::memory::desc a({rows, key.k}, dt::bf16, key.trans_a ? dims{1, lda} : dims{lda, 1});
  const dnnl::memory::desc b({key.k, key.n}, dt::bf16,
                             key.trans_b ? dims{1, key.ldb} : dims{key.ldb, 1});
  const dnnl::memory::desc c({rows, key.n}, dt::f32, dims{ldc, 1});
  dnnl::primitive_attr attributes;
  attributes.set_scratchpad_mode(dnnl::scratchpad_mode::user);
  if (key.accumulate) {
    dnnl::post_ops ops;
    ops.append_sum(1.0f);
    attributes.set_post_ops(ops);
  }
  OneThread one;
  return dnnl::matmul::primitive_desc(dnnl::matmul::desc(a, b, c), attributes, ctx.engine);
}

const std::string& reference_kernel(Context& ctx, Key key) {
  key.rows = kMaxRows;
  key.lda = key.ldc = 0;
  auto found = ctx.reference_kernel.find(key);
  if (found == ctx.reference_kernel.end())
    found =
        ctx.reference_kernel.emplace(key, make_descriptor(ctx, key, kMaxRows, true).impl_info_str())
            .first;
  return found->second;
}

// same_kernel: copy and pad the part if needed so that it runs the kernel of a full contiguous
// part; otherwise the part runs whatever oneDNN picks for it.
std::shared_ptr<const Plan> make_plan(Context& ctx, const Key& key, bool same_kernel) {
  auto plan = std::make_shared<Plan>();
  auto descriptor = make_descriptor(ctx, key, key.rows, false);
  if (same_kernel && descriptor.impl_info_str() != reference_kernel(ctx, key)) {
    const std::string& reference = reference_kernel(ctx, key);
    plan->copied = true;
    for (int rows = key.rows;; rows = rows < 128 ? rows + 1 : rows * 2) {
      const int tried = std::min(std::max(rows, key.rows), std::max(kMaxRows, key.rows));
      descriptor = make_descriptor(ctx, key, tried, true);
      plan->copy_rows = tried;
      if (descriptor.impl_info_str() == reference || tried >= kMaxRows) break;
    }
    if (descriptor.impl_info_str() != reference)
      throw std::runtime_error("gemm_bf16: no padding of " + std::to_string(key.rows) +
                               " rows selects oneDNN's kernel " + reference);
  }
  plan->a = descriptor.src_desc();
  plan->b = descriptor.weights_desc();
  plan->c = descriptor.dst_desc();
  plan->scratchpad = descriptor.scratchpad_desc();
  plan->scratchpad_bytes = plan->scratchpad.get_size();
  OneThread one;
  plan->primitive = dnnl::matmul(descriptor);
  return plan;
}

std::shared_ptr<const Plan> find_plan(Context& ctx, const Key& key, bool same_kernel) {
  auto found = ctx.plans.find(key);
  if (found != ctx.plans.end()) return found->second;
  // Workloads with ever-changing row counts would grow the table without bound.
  if (ctx.plans.size() >= 4096) ctx.plans.clear();
  return ctx.plans.emplace(key, make_plan(ctx, key, same_kernel)).first->second;
}

void execute(Context& ctx, const Plan& plan, int thread, void* scratch, const bf16* a,
             const bf16* b, float* c) {
  const dnnl::engine& engine = ctx.engine;
  dnnl::stream& stream = ctx.streams[static_cast<size_t>(thread)];
  const dnnl::memory a_memory(plan.a, engine, const_cast<bf16*>(a));
  const dnnl::memory b_memory(plan.b, engine, const_cast<bf16*>(b));
  const dnnl::memory c_memory(plan.c, engine, c);
  const dnnl::memory scratch_memory(plan.scratchpad, engine, scratch);
  plan.primitive.execute(stream, {{DNNL_ARG_SRC, a_memory},
                                  {DNNL_ARG_WEIGHTS, b_memory},
                                  {DNNL_ARG_DST, c_memory},
                                  {DNNL_ARG_SCRATCHPAD, scratch_memory}});
  stream.wait();
}

// One part: rows x k of op(A) at a (row stride lda) times op(B), into C at c.
void run_part(Context& ctx, const Plan& plan, int thread, bool trans_a, int rows, int n, int k,
              const bf16* a, int lda, const bf16* b, float* c, int ldc, bool summing) {
  unsigned char* workspace = ctx.workspaces[static_cast<size_t>(thread)].data();
  void* scratch = workspace;
  if (!plan.copied) {
    execute(ctx, plan, thread, scratch, a, b, c);
    return;
  }
  workspace += round_up(static_cast<int64_t>(plan.scratchpad_bytes), 64);
  const int64_t padded = plan.copy_rows;
  bf16* a_copy = reinterpret_cast<bf16*>(workspace);
  workspace += round_up(static_cast<int64_t>(plan.a.get_size()), 64);
  float* c_copy = reinterpret_cast<float*>(workspace);
  if (trans_a) {  // A is stored k x lda; the part is `rows` of its columns
    for (int64_t kk = 0; kk < k; ++kk) {
      std::copy(a + kk * lda, a + kk * lda + rows, a_copy + kk * padded);
      std::fill(a_copy + kk * padded + rows, a_copy + (kk + 1) * padded, bf16(0));
    }
  } else {
    for (int64_t r = 0; r < rows; ++r) std::copy(a + r * lda, a + r * lda + k, a_copy + r * k);
    std::fill(a_copy + static_cast<int64_t>(rows) * k, a_copy + padded * k, bf16(0));
  }
  if (summing)
    for (int64_t r = 0; r < rows; ++r) std::copy(c + r * ldc, c + r * ldc + n, c_copy + r * n);
  std::fill(c_copy + static_cast<int64_t>(rows) * n, c_copy + padded * n, 0.0f);
  execute(ctx, plan, thread, scratch, a_copy, b, c_copy);
  for (int64_t r = 0; r < rows; ++r) std::copy(c_copy + r * n, c_copy + r * n + n, c + r * ldc);
}

std::string probe_kernel() {
  try {
    Context& ctx = context();
    std::lock_guard lock(ctx.mutex);
    return reference_kernel(ctx, Key{false, false, false, kMaxRows, 256, 256, 0, 256, 0});
  } catch (const std::exception&) {
    return {};
  }
}

const std::string& kernel_name() {
  static const std::string name = probe_kernel();
  return name;
}

}  // namespace

std::string bf16_gemm_implementation() {
  return bf16_gemm_available() ? kernel_name() : std::string();
}

bool bf16_gemm_available() {
  // A native kernel: AMX ("brg:avx512_core_amx_bf16") or AVX512-BF16 ("brg:avx512_core_bf16"),
  // not the reference loops or an fp32 emulation.
  const std::string& name = kernel_name();
  return name.find("brg:") == 0 && name.find("bf16") != std::string::npos;
}

void gemm_bf16(Trans trans_a, Trans trans_b, int m, int n, int k, const bf16* a, int lda,
               const bf16* b, int ldb, bool accumulate, float* c, int ldc) {
  if (m <= 0 || n <= 0) return;
  if (k <= 0) {
    if (!accumulate)
      for (int64_t r = 0; r < m; ++r) std::fill(c + r * ldc, c + r * ldc + n, 0.0f);
    return;
  }
  if (!bf16_gemm_available())
    throw std::runtime_error("gemm_bf16: oneDNN has no native bf16 matmul on this CPU");
  const bool ta = trans_a == Trans::Yes, tb = trans_b == Trans::Yes;
  const int threads = std::max(1, num_threads());

  // Parts of C's rows: by thread count for row-wise GEMMs, of a fixed size for op(A) = A^T.
  int part_rows;
  if (ta) {
    part_rows = std::min(m, kTransposedRows);
  } else {
    const int per_thread = (m + threads - 1) / threads;
    part_rows = static_cast<int>(std::min<int64_t>({m, kMaxRows, round_up(per_thread, kAlign)}));
  }
  const int parts = (m + part_rows - 1) / part_rows;
  const int last_rows = m - (parts - 1) * part_rows;
  const int team = std::min(threads, parts);

  // Reduction slices of a row-wise GEMM, each with dense operands: A's slice is copied per part
  // unless A already is dense, B's unless its rows are (op(B) = B with ldb = n).
  int depth = k, slices = 1;
  if (!ta && k > kMaxDepth) {
    slices = (k + kMaxDepth - 1) / kMaxDepth;
    depth = static_cast<int>(round_up((k + slices - 1) / slices, kAlign));
    slices = (k + depth - 1) / depth;
  }
  const int last_depth = k - (slices - 1) * depth;
  const bool copy_a = !ta && (slices > 1 || lda != k);
  const bool copy_b = !ta && (tb ? (slices > 1 || ldb != k) : ldb != n);
  const auto slice_depth = [&](int slice) { return slice + 1 == slices ? last_depth : depth; };
  const auto slice_ldb = [&](int slice) { return copy_b ? (tb ? slice_depth(slice) : n) : ldb; };
  // Where slice s of op(B) starts, in b or in the copy.
  const auto slice_b = [&](Context& ctx, int slice) -> const bf16* {
    const int64_t k0 = static_cast<int64_t>(slice) * depth;
    if (copy_b) return ctx.b_copy.data() + k0 * n;
    return tb ? b + k0 : b + k0 * ldb;
  };

  Context& ctx = context();
  std::shared_ptr<const Plan> plans[2][2][2];  // [last part][last slice][summing]
  {
    std::lock_guard lock(ctx.mutex);
    size_t bytes = 0;
    for (int last_part = parts > 1 ? 0 : 1; last_part < 2; ++last_part) {
      for (int slice = 0; slice < slices; ++slice) {
        const int last_slice = slice + 1 == slices, summing = accumulate || slice > 0;
        auto& plan = plans[last_part][last_slice][summing];
        if (plan) continue;
        const Key key{ta,
                      tb,
                      summing == 1,
                      last_part ? last_rows : part_rows,
                      n,
                      slice_depth(slice),
                      copy_a ? slice_depth(slice) : lda,
                      slice_ldb(slice),
                      ldc};
        plan = find_plan(ctx, key, !ta);
        bytes = std::max(bytes, plan->workspace_bytes());
      }
    }
    while (ctx.streams.size() < static_cast<size_t>(team)) ctx.streams.emplace_back(ctx.engine);
    ctx.workspaces.resize(std::max(ctx.workspaces.size(), static_cast<size_t>(team)));
    ctx.slices.resize(std::max(ctx.slices.size(), static_cast<size_t>(team)));
    for (int t = 0; t < team; ++t) {
      auto& workspace = ctx.workspaces[static_cast<size_t>(t)];
      if (workspace.size() < bytes) workspace.resize(bytes);
      auto& slice = ctx.slices[static_cast<size_t>(t)];
      if (copy_a && slice.size() < static_cast<size_t>(part_rows) * depth)
        slice.resize(static_cast<size_t>(part_rows) * depth);
    }
    if (copy_b) {
      if (ctx.b_copy.size() < static_cast<size_t>(k) * n)
        ctx.b_copy.resize(static_cast<size_t>(k) * n);
      for (int slice = 0; slice < slices; ++slice) {
        const int64_t k0 = static_cast<int64_t>(slice) * depth, kc = slice_depth(slice);
        bf16* dst = ctx.b_copy.data() + k0 * n;
        if (tb) {  // B is stored n x ldb: columns k0.. of every row, as n x kc
          for (int64_t j = 0; j < n; ++j)
            std::copy(b + j * ldb + k0, b + j * ldb + k0 + kc, dst + j * kc);
        } else {
          for (int64_t kk = 0; kk < kc; ++kk)
            std::copy(b + (k0 + kk) * ldb, b + (k0 + kk) * ldb + n, dst + kk * n);
        }
      }
    }
    // The parts run without the lock: concurrent gemm_bf16 calls from different threads would
    // share these buffers, so nn allows one caller at a time (like an Mlp).
  }

  std::exception_ptr error;
#pragma omp parallel for num_threads(team) schedule(static)
  for (int part = 0; part < parts; ++part) {
    const int thread = omp_get_thread_num();
    const int64_t row0 = static_cast<int64_t>(part) * part_rows;
    const bool last_part = part + 1 == parts;
    const int rows = last_part ? last_rows : part_rows;
    const bf16* a_part = ta ? a + row0 : a + row0 * lda;
    float* c_part = c + row0 * ldc;
    try {
      for (int slice = 0; slice < slices; ++slice) {
        const bool last_slice = slice + 1 == slices, summing = accumulate || slice > 0;
        const int kc = slice_depth(slice);
        const int64_t k0 = static_cast<int64_t>(slice) * depth;
        const bf16* a_slice = a_part + k0;
        int a_stride = lda;
        if (copy_a) {
          bf16* dense = ctx.slices[static_cast<size_t>(thread)].data();
          for (int64_t r = 0; r < rows; ++r)
            std::copy(a_part + r * lda + k0, a_part + r * lda + k0 + kc, dense + r * kc);
          a_slice = dense;
          a_stride = kc;
        }
        run_part(ctx, *plans[last_part][last_slice][summing], thread, ta, rows, n, kc, a_slice,
                 a_stride, slice_b(ctx, slice), c_part, ldc, summing);
      }
    } catch (...) {
#pragma omp critical(mpyr_nn_gemm_bf16_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

#else  // no oneDNN in this build

bool bf16_gemm_available() { return false; }
std::string bf16_gemm_implementation() { return {}; }
void gemm_bf16(Trans, Trans, int, int, int, const bf16*, int, const bf16*, int, bool, float*, int) {
  throw std::runtime_error("gemm_bf16: this build has no oneDNN (libdnnl-dev)");
}

#endif

}  // namespace mpyr::nn
