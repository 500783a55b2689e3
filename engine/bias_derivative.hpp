// Velocity derivative of the bias forces, D = d(C(q, v) v) / dv, for the implicit treatment of
// Coriolis and centrifugal terms. Explicit, they make a step unstable once h * |omega| nears 1;
// with (M + h D) on the left-hand side the step stays stable at the speeds the humanoid reaches.
// D is not symmetric but has the tree sparsity of M: D(i, j) != 0 only if i, j are on one path.
#pragma once

#include "engine/block_data.hpp"

namespace mpyr::engine {

// The part of a subtree's force derivative that is linear in the perturbed axis S:
// d(f_c)/d(qvel_j) = I_c Psi_j + B_c S_j with B_c = H(h_c) - K_c, where h_c = I_c v_c is the body's
// momentum, H(h) x = x x* h, and K_c = A + A^T for A = I_c [v_c x]. K_c has the form
// [[K11, [p]x], [-[p]x, 0]] (K11 symmetric), so a subtree's sum of B is 15 numbers.
template <class L>
struct SubtreeCoriolis {
  L kxx, kyy, kzz, kxy, kxz, kyz;  // K11
  Vec3<L> p;                        // K12 = [p]x, p = h x omega - m u (h the first moment)
  Force<L> momentum;                // sum of I v over the subtree
};

template <class L>
MPYR_LANE_INLINE SubtreeCoriolis<L>& operator+=(SubtreeCoriolis<L>& a, const SubtreeCoriolis<L>& b) {
  a.kxx += b.kxx;
  a.kyy += b.kyy;
  a.kzz += b.kzz;
  a.kxy += b.kxy;
  a.kxz += b.kxz;
  a.kyz += b.kyz;
  a.p += b.p;
  a.momentum += b.momentum;
  return a;
}

template <class L>
struct BiasDerivativeScratch {
  // column by column (the general path)
  std::vector<Motion<L>> acceleration;  // per body: d(acceleration)/d(qvel_j)
  std::vector<Force<L>> force;          // per body: d(subtree force)/d(qvel_j)
  std::vector<Force<L>> momentum;       // per body: I v, the same for every column
  std::vector<unsigned char> feeds;     // nv x nv: 1 where perturbing dof j changes dof d's axis rate
  // recursive (every model whose linear dofs sit on bodies without jointed ancestors)
  bool recursive = false;
  std::vector<SubtreeCoriolis<L>> subtree;  // per body, summed over its subtree
  std::vector<Motion<L>> psi;               // per dof j: d(a_c)/d(qvel_j) = psi_j + S_j x v_c below j
  std::vector<Force<L>> inertia_axis;       // per dof i: Ic(body(i)) S_i
  std::vector<Force<L>> row_coriolis;       // per dof i: B(body(i))^T S_i
  std::vector<Force<L>> column_force;       // per dof j: d(F_body(j))/d(qvel_j) = Ic Psi_j + B S_j
  void resize(const Model& m);
};

// Adds scale * D to a tree-sparse pair: lower[row i, position p] holds entry (i, ancestor_p(i)),
// upper[row i, position p] holds entry (ancestor_p(i), i); position 0 is the diagonal (in lower).
// `composite` holds the subtree (composite) inertias of mass_matrix. Where scratch.recursive holds
// it shares the per-body work between columns (O(nbody + nnz) spatial products); otherwise it
// differentiates RNE column by column over each dof's subtree.
template <class L>
void add_bias_velocity_derivative(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                                  const Velocities<L>& vel, const SpatialInertia<L>* composite, const L* qvel,
                                  double scale, L* lower, L* upper, BiasDerivativeScratch<L>& scratch);

// The column-by-column derivative on any model (the reference the recursive path is tested against).
template <class L>
void add_bias_velocity_derivative_by_columns(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                                             const Velocities<L>& vel, const L* qvel, double scale, L* lower,
                                             L* upper, BiasDerivativeScratch<L>& scratch);

// In-place LU of a tree-sparse nonsymmetric matrix (no fill-in), eliminating from the leaves, and
// the solve x <- A^-1 x. After factorisation lower/upper hold the multipliers, lower[0] the pivots.
template <class L>
void factorize_lu(const TreeLayout& layout, L* lower, L* upper);
template <class L>
void solve_lu(const TreeLayout& layout, const L* lower, const L* upper, L* x);

}  // namespace mpyr::engine
