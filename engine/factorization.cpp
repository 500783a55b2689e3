// Tree-sparse LDL^T over the lane type. Eliminating from the leaves, the update of ancestor row a
// by row k touches exactly row a's stored entries, which are the suffix of row k starting at a.
#include "engine/factorization.hpp"

#include "engine/lane.hpp"

namespace mpyr::engine {

namespace {

// Runs of consecutive dofs each the parent of the next (a free joint's six, a body's hinges, a
// limb without branches) are eliminated together, up to kMaxRun dofs at a time.
constexpr int kMaxRun = 32;

// The lowest dof of the run that ends at hi.
inline int run_start(const TreeLayout& layout, int hi) {
  int lo = hi;
  while (lo > 0 && hi - lo + 1 < kMaxRun && layout.follows_previous[lo]) --lo;
  return lo;
}

// Row x (length len) receives the updates of the run's rows k = hi down to k_last:
// row_x[q] -= (row_k[pos(k)] / pivot_k) row_k[pos(k) + q], pos(k) = k - base. Four entries at a
// time are held in registers over the sources and stored once; each entry still takes the
// updates in descending k, as the one-row-at-a-time elimination applies them.
template <class L>
inline void ldl_update_row(L* matrix, const TreeLayout& layout, L* row_x, int len, int hi, int k_last, int base,
                           const L* inverse_pivot, int lo) {
  int q = 0;
  for (; q + 4 <= len; q += 4) {
    L t0 = row_x[q], t1 = row_x[q + 1], t2 = row_x[q + 2], t3 = row_x[q + 3];
    for (int k = hi; k >= k_last; --k) {
      const L* row_k = matrix + layout.row_start[k] + (k - base);
      const L scaled = row_k[0] * inverse_pivot[k - lo];
      t0 -= scaled * row_k[q];
      t1 -= scaled * row_k[q + 1];
      t2 -= scaled * row_k[q + 2];
      t3 -= scaled * row_k[q + 3];
    }
    row_x[q] = t0;
    row_x[q + 1] = t1;
    row_x[q + 2] = t2;
    row_x[q + 3] = t3;
  }
  for (; q < len; ++q) {
    L t = row_x[q];
    for (int k = hi; k >= k_last; --k) {
      const L* row_k = matrix + layout.row_start[k] + (k - base);
      t -= (row_k[0] * inverse_pivot[k - lo]) * row_k[q];
    }
    row_x[q] = t;
  }
}

}  // namespace

// Leaves first. Row k's update of an ancestor row a (row_a[q] -= L(k, a) row_k[p + q], L(k, a) =
// row_k[p] / pivot_k, p the position of a in row k) is applied run by run: inside a run the rows
// below a target are final when it is updated, and a row's entries are scaled by its pivot only
// after the whole run has used them unscaled, so every entry sees the same operations in the same
// order as in the row-by-row elimination.
template <class L>
void factorize_ldl(const TreeLayout& layout, L* matrix) {
  L inverse_pivot[kMaxRun];
  for (int hi = layout.nv - 1; hi >= 0;) {
    const int lo = run_start(layout, hi);
    inverse_pivot[hi - lo] = splat<L>(1.0) / matrix[layout.row_start[hi]];
    for (int e = hi - 1; e >= lo; --e) {
      L* row_e = matrix + layout.row_start[e];
      ldl_update_row(matrix, layout, row_e, layout.row_length[e], hi, e + 1, e, inverse_pivot, lo);
      inverse_pivot[e - lo] = splat<L>(1.0) / row_e[0];
    }
    // The ancestors above the run: position (k - lo) + 1 + i of row k is ancestor i of lo.
    const int above = layout.row_length[lo] - 1;
    const int* ancestors = layout.row_dofs.data() + layout.row_start[lo] + 1;
    for (int i = 0; i < above; ++i) {
      const int a = ancestors[i];
      ldl_update_row(matrix, layout, matrix + layout.row_start[a], layout.row_length[a], hi, lo, lo - 1 - i,
                     inverse_pivot, lo);
    }
    for (int k = hi; k >= lo; --k) {
      L* row_k = matrix + layout.row_start[k];
      for (int p = 1; p < layout.row_length[k]; ++p) row_k[p] = row_k[p] * inverse_pivot[k - lo];
    }
    hi = lo - 1;
  }
}

template <class L>
void solve_ldl(const TreeLayout& layout, const L* factor, L* x) {
  // L^T y = b, leaves first
  for (int k = layout.nv - 1; k >= 0; --k) {
    const L* row = factor + layout.row_start[k];
    const int* cols = layout.row_dofs.data() + layout.row_start[k];
    for (int p = 1; p < layout.row_length[k]; ++p) x[cols[p]] -= row[p] * x[k];
  }
  for (int k = 0; k < layout.nv; ++k) x[k] = x[k] / factor[layout.row_start[k]];
  // L x = z, root first
  for (int k = 0; k < layout.nv; ++k) {
    const L* row = factor + layout.row_start[k];
    const int* cols = layout.row_dofs.data() + layout.row_start[k];
    L acc = x[k];
    for (int p = 1; p < layout.row_length[k]; ++p) acc -= row[p] * x[cols[p]];
    x[k] = acc;
  }
}

template void factorize_ldl<double>(const TreeLayout&, double*);
template void factorize_ldl<FloatPack>(const TreeLayout&, FloatPack*);
template void solve_ldl<double>(const TreeLayout&, const double*, double*);
template void solve_ldl<FloatPack>(const TreeLayout&, const FloatPack*, FloatPack*);

}  // namespace mpyr::engine
