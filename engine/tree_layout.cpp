// Builds the tree-sparse index tables from the dof tree of a Model.
#include "engine/tree_layout.hpp"

namespace mpyr::engine {

TreeLayout TreeLayout::build(const Model& model) {
  TreeLayout t;
  t.nv = model.nv;
  t.row_start.assign(model.nv + 1, 0);
  t.row_length.assign(model.nv, 0);
  for (int i = 0; i < model.nv; ++i) {
    t.row_length[i] = model.dof_depth[i];
    t.row_start[i + 1] = t.row_start[i] + t.row_length[i];
    for (int j = i; j >= 0; j = model.dof_parent[j]) t.row_dofs.push_back(j);
  }
  t.follows_previous.assign(model.nv, 0);
  for (int i = 1; i < model.nv; ++i) t.follows_previous[i] = model.dof_parent[i] == i - 1 ? 1 : 0;
  t.body_root.assign(model.nbody(), 0);
  for (int b = 1; b < model.nbody(); ++b) {
    t.body_root[b] = model.body_parent[b] == 0 ? b : t.body_root[model.body_parent[b]];
  }
  t.body_subtree_end.assign(model.nbody(), model.nbody());
  for (int b = 0; b < model.nbody(); ++b) {
    for (int c = b + 1; c < model.nbody(); ++c) {
      if (model.body_depth[c] <= model.body_depth[b]) {
        t.body_subtree_end[b] = c;
        break;
      }
    }
  }
  t.dof_words = (model.nv + 31) / 32;
  t.body_dof_bits.assign(static_cast<size_t>(model.nbody()) * t.dof_words, 0u);
  for (int b = 1; b < model.nbody(); ++b) {
    int last = -1;  // deepest dof at or above b
    for (int a = b; a > 0 && last < 0; a = model.body_parent[a]) {
      if (model.body_dof_count[a] > 0) last = model.body_dof_start[a] + model.body_dof_count[a] - 1;
    }
    for (int j = last; j >= 0; j = model.dof_parent[j]) {
      t.body_dof_bits[static_cast<size_t>(b) * t.dof_words + j / 32] |= 1u << (j % 32);
    }
  }
  return t;
}

}  // namespace mpyr::engine
