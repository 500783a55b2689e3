// Velocity derivative of the bias forces, D = d(C(q, v) v) / dv, for the implicit treatment of
// Coriolis and centrifugal terms. Explicit, they make a step unstable once h * |omega| nears 1;
// with (M + h D) on the left-hand side the step stays stable at the speeds the humanoid reaches.
// D is not symmetric but has the tree sparsity of M: D(i, j) != 0 only if i, j are on one path.
#pragma once

#include "engine/block_data.hpp"

namespace mpyr::engine {

template <class L>
struct BiasDerivativeScratch {
  std::vector<Motion<L>> acceleration;  // per body: d(acceleration)/d(qvel_j)
  std::vector<Force<L>> force;          // per body: d(subtree force)/d(qvel_j)
  std::vector<Force<L>> momentum;       // per body: I v, the same for every column
  std::vector<unsigned char> feeds;     // nv x nv: 1 where perturbing dof j changes dof d's axis rate
  void resize(const Model& m);
};

// Adds scale * D to a tree-sparse pair: lower[row i, position p] holds entry (i, ancestor_p(i)),
// upper[row i, position p] holds entry (ancestor_p(i), i); position 0 is the diagonal (in lower).
template <class L>
void add_bias_velocity_derivative(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                                  const Velocities<L>& vel, const L* qvel, double scale, L* lower, L* upper,
                                  BiasDerivativeScratch<L>& scratch);

// In-place LU of a tree-sparse nonsymmetric matrix (no fill-in), eliminating from the leaves, and
// the solve x <- A^-1 x. After factorisation lower/upper hold the multipliers, lower[0] the pivots.
template <class L>
void factorize_lu(const TreeLayout& layout, L* lower, L* upper);
template <class L>
void solve_lu(const TreeLayout& layout, const L* lower, const L* upper, L* x);

}  // namespace mpyr::engine
