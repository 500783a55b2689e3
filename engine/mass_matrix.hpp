// Stage 3a of step(): joint-space mass matrix by the composite-rigid-body algorithm (CRBA), stored
// tree-sparse (see tree_layout.hpp), armature included on the diagonal.
#pragma once

#include "engine/block_data.hpp"

namespace mpyr::engine {

// composite: nbody scratch entries. mass_matrix: layout.nnz() entries.
template <class L>
void mass_matrix(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                 SpatialInertia<L>* composite, L* mass_matrix);

}  // namespace mpyr::engine
