// Tree-sparse LDL^T over the lane type. Eliminating from the leaves, the update of ancestor row a
// by row k touches exactly row a's stored entries, which are the suffix of row k starting at a.
#include "engine/factorization.hpp"

#include "engine/lane.hpp"

namespace mpyr::engine {

template <class L>
void factorize_ldl(const TreeLayout& layout, L* matrix) {
  for (int k = layout.nv - 1; k >= 0; --k) {
    L* row_k = matrix + layout.row_start[k];
    const int len_k = layout.row_length[k];
    const L inv_diag = splat<L>(1.0) / row_k[0];
    for (int p = 1; p < len_k; ++p) {
      const int a = layout.row_dofs[layout.row_start[k] + p];
      const L scaled = row_k[p] * inv_diag;
      L* row_a = matrix + layout.row_start[a];
      const int len_a = layout.row_length[a];  // == len_k - p
      for (int q = 0; q < len_a; ++q) row_a[q] -= scaled * row_k[p + q];
      row_k[p] = scaled;
    }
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
