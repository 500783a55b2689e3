// Stage 3c of step(): tree-sparse L^T D L factorisation of the (implicit-PD augmented) mass matrix
// and solves with it. No fill-in: the sparsity of L is the dof tree itself.
#pragma once

#include "engine/tree_layout.hpp"

namespace mpyr::engine {

// In place: on return row i holds D(i) at position 0 and L(i, ancestor) after it.
template <class L>
void factorize_ldl(const TreeLayout& layout, L* matrix);

// x <- M^-1 x using the factor from factorize_ldl.
template <class L>
void solve_ldl(const TreeLayout& layout, const L* factor, L* x);

}  // namespace mpyr::engine
