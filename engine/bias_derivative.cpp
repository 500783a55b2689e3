// D = d(bias)/d(qvel) column by column: perturbing qvel_j changes the velocity of every body in
// the subtree of dof j by S_j and, through the dof-axis rates, their accelerations; RNE's force
// recursion is differentiated along that subtree only, then projected on the dof axes.
#include "engine/bias_derivative.hpp"

#include <algorithm>

namespace mpyr::engine {

namespace {

// Rotational dofs of one free or ball joint share the velocity "before the joint" (see
// body_velocities), so they do not feed each other's axis rate; translation axes have no rate.
bool feeds_axis_rate(const Model& model, int j, int d) {
  const int joint_j = model.dof_joint[j], joint_d = model.dof_joint[d];
  const JointType type_d = model.joint_type[joint_d];
  if (model.dof_is_linear(d)) return false;
  if (joint_j == joint_d && type_d != JointType::Hinge) {
    const int local_j = j - model.joint_dof_adr[joint_j];
    const bool j_rotational = type_d == JointType::Ball || local_j >= 3;
    if (j_rotational) return false;
  }
  return true;
}

}  // namespace

template <class L>
void BiasDerivativeScratch<L>::resize(const Model& m) {
  acceleration.resize(m.nbody());
  force.resize(m.nbody());
  momentum.resize(m.nbody());
  feeds.resize(static_cast<size_t>(m.nv) * m.nv);
  for (int j = 0; j < m.nv; ++j)
    for (int d = 0; d < m.nv; ++d) feeds[static_cast<size_t>(j) * m.nv + d] = feeds_axis_rate(m, j, d) ? 1 : 0;
}

template <class L>
void add_bias_velocity_derivative(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                                  const Velocities<L>& vel, const L* qvel, double scale, L* lower, L* upper,
                                  BiasDerivativeScratch<L>& s) {
  const L factor = splat<L>(scale);
  for (int b = 1; b < model.nbody(); ++b) s.momentum[b] = kin.body_inertia[b] * vel.body_velocity[b];
  for (int j = 0; j < model.nv; ++j) {
    const int bj = model.dof_body[j];
    const int end = layout.body_subtree_end[bj];
    const Motion<L>& Sj = kin.dof_axis[j];
    for (int c = bj; c < end; ++c) {
      Motion<L> da = c == bj ? zero_motion<L>() : s.acceleration[model.body_parent[c]];
      const int d0 = model.body_dof_start[c], d1 = d0 + model.body_dof_count[c];
      for (int d = d0; d < d1; ++d) {
        if (c == bj && d < j) continue;
        if (d == j) {
          da = da + vel.dof_axis_rate[j];
        } else if (s.feeds[static_cast<size_t>(j) * model.nv + d]) {
          da = da + qvel[d] * cross_motion(Sj, kin.dof_axis[d]);
        }
      }
      s.acceleration[c] = da;
      const SpatialInertia<L>& I = kin.body_inertia[c];
      const Motion<L>& v = vel.body_velocity[c];
      s.force[c] = I * da + cross_force(Sj, s.momentum[c]) + cross_force(v, I * Sj);
    }
    for (int c = end - 1; c > bj; --c) s.force[model.body_parent[c]] += s.force[c];

    // rows below j: dofs of the subtree after j
    int dof_end = j + 1;
    for (int c = bj; c < end; ++c) {
      if (model.body_dof_count[c] > 0) dof_end = std::max(dof_end, model.body_dof_start[c] + model.body_dof_count[c]);
    }
    for (int i = j; i < dof_end; ++i) {
      const L value = factor * dot(kin.dof_axis[i], s.force[model.dof_body[i]]);
      if (i == j) {
        lower[layout.row_start[j]] += value;
      } else {
        lower[layout.row_start[i] + model.dof_depth[i] - model.dof_depth[j]] += value;
      }
    }
    // rows above j: its ancestors see the whole change of the subtree force
    for (int p = 1; p < layout.row_length[j]; ++p) {
      const int i = layout.row_dofs[layout.row_start[j] + p];
      upper[layout.row_start[j] + p] += factor * dot(kin.dof_axis[i], s.force[bj]);
    }
  }
}

template <class L>
void factorize_lu(const TreeLayout& layout, L* lower, L* upper) {
  for (int k = layout.nv - 1; k >= 0; --k) {
    L* row_k = lower + layout.row_start[k];  // A(k, ancestor)
    L* col_k = upper + layout.row_start[k];  // A(ancestor, k)
    const int len_k = layout.row_length[k];
    const L inv_pivot = splat<L>(1.0) / row_k[0];
    for (int p = 1; p < len_k; ++p) {
      const int a = layout.row_dofs[layout.row_start[k] + p];
      const L col_scaled = col_k[p] * inv_pivot;  // A(a, k) / pivot
      const L row_scaled = row_k[p] * inv_pivot;  // A(k, a) / pivot
      L* lower_a = lower + layout.row_start[a];
      L* upper_a = upper + layout.row_start[a];
      const int len_a = layout.row_length[a];  // == len_k - p
      for (int q = 0; q < len_a; ++q) lower_a[q] -= col_scaled * row_k[p + q];
      for (int q = 1; q < len_a; ++q) upper_a[q] -= row_scaled * col_k[p + q];
      row_k[p] = row_scaled;
      col_k[p] = col_scaled;
    }
  }
}

template <class L>
void solve_lu(const TreeLayout& layout, const L* lower, const L* upper, L* x) {
  for (int k = layout.nv - 1; k >= 0; --k) {
    const L* col = upper + layout.row_start[k];
    const int* cols = layout.row_dofs.data() + layout.row_start[k];
    for (int p = 1; p < layout.row_length[k]; ++p) x[cols[p]] -= col[p] * x[k];
  }
  for (int k = 0; k < layout.nv; ++k) {
    const L* row = lower + layout.row_start[k];
    const int* cols = layout.row_dofs.data() + layout.row_start[k];
    L acc = x[k] / row[0];
    for (int p = 1; p < layout.row_length[k]; ++p) acc -= row[p] * x[cols[p]];
    x[k] = acc;
  }
}

#define MPYR_INSTANTIATE(L)                                                                                     \
  template struct BiasDerivativeScratch<L>;                                                                     \
  template void add_bias_velocity_derivative<L>(const Model&, const TreeLayout&, const Kinematics<L>&,         \
                                                const Velocities<L>&, const L*, double, L*, L*,                 \
                                                BiasDerivativeScratch<L>&);                                     \
  template void factorize_lu<L>(const TreeLayout&, L*, L*);                                                     \
  template void solve_lu<L>(const TreeLayout&, const L*, const L*, L*);
MPYR_INSTANTIATE(double)
MPYR_INSTANTIATE(FloatPack)
#undef MPYR_INSTANTIATE

}  // namespace mpyr::engine
