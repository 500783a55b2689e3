// TreeLayout: index tables derived once from a Model for the tree-sparse mass matrix.
// Row i of the sparse matrix holds the entries (i, i), (i, parent(i)), (i, parent(parent(i))), ...
// so the row of an ancestor a of i is a suffix of row i: factorisation updates are contiguous.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/model.hpp"

namespace mpyr::engine {

struct TreeLayout {
  int nv = 0;
  std::vector<int> row_start;   // nv + 1 entries into the sparse storage
  std::vector<int> row_length;  // = dof depth
  std::vector<int> row_dofs;    // for each stored entry, its column dof
  // Per dof: 1 when its parent is the dof just before it, so that d - 1, d form a chain (row d is
  // d followed by row d - 1). Runs of such dofs are eliminated together by the factorisation and
  // the contact solve.
  std::vector<std::uint8_t> follows_previous;
  std::vector<int> body_root;   // per body: the child of the world that heads its tree (0 for the world)
  // Per body, a bit set over dofs: bit j is set when dof j moves the body (j on its path to the
  // root). Stored as dof_words 32-bit words per body, so lanes can gather it by body index.
  int dof_words = 0;
  std::vector<std::uint32_t> body_dof_bits;
  std::vector<int> body_subtree_end;  // bodies are in depth-first order: subtree of b = [b, end)
  int nnz() const { return row_start.empty() ? 0 : row_start.back(); }

  static TreeLayout build(const Model& model);
};

}  // namespace mpyr::engine
