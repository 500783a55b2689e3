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
  t.body_root.assign(model.nbody(), 0);
  for (int b = 1; b < model.nbody(); ++b) {
    t.body_root[b] = model.body_parent[b] == 0 ? b : t.body_root[model.body_parent[b]];
  }
  return t;
}

}  // namespace mpyr::engine
