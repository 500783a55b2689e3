// CRBA over the lane type: composite inertias leaf to root, then M(i, j) = S_j . (Ic(body(i)) S_i)
// for every ancestor j of i. All quantities share world axes and the tree's reference point, so no
// frame transforms are needed between bodies.
#include "engine/mass_matrix.hpp"

namespace mpyr::engine {

template <class L>
void mass_matrix(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                 SpatialInertia<L>* composite, L* mass_matrix) {
  const int nb = model.nbody();
  for (int b = 0; b < nb; ++b) composite[b] = kin.body_inertia[b];
  for (int b = nb - 1; b > 0; --b) {
    const int parent = model.body_parent[b];
    if (parent > 0) composite[parent] += composite[b];
  }
  for (int i = 0; i < model.nv; ++i) {
    const Force<L> f = composite[model.dof_body[i]] * kin.dof_axis[i];
    L* row = mass_matrix + layout.row_start[i];
    const int* cols = layout.row_dofs.data() + layout.row_start[i];
    for (int k = 0; k < layout.row_length[i]; ++k) row[k] = dot(kin.dof_axis[cols[k]], f);
    row[0] += splat<L>(model.dof_armature[i]);
  }
}

template void mass_matrix<double>(const Model&, const TreeLayout&, const Kinematics<double>&,
                                  SpatialInertia<double>*, double*);
template void mass_matrix<FloatPack>(const Model&, const TreeLayout&, const Kinematics<FloatPack>&,
                                     SpatialInertia<FloatPack>*, FloatPack*);

}  // namespace mpyr::engine
