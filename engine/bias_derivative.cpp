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
  // Below a column's body every dof must feed it and add its axis to the body velocity, so that
  // d(a_c)/d(qvel_j) = psi_j + S_j x v_c; a linear dof under a jointed body breaks that.
  recursive = true;
  for (int d = 0; d < m.nv; ++d) {
    if (!m.dof_is_linear(d)) continue;
    for (int b = m.body_parent[m.dof_body[d]]; b > 0; b = m.body_parent[b])
      if (m.body_dof_count[b] > 0) recursive = false;
  }
  subtree.resize(m.nbody());
  psi.resize(m.nv);
  inertia_axis.resize(m.nv);
  row_coriolis.resize(m.nv);
  column_force.resize(m.nv);
}

template <class L>
void add_bias_velocity_derivative_by_columns(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                                             const Velocities<L>& vel, const L* qvel, double scale, L* lower,
                                             L* upper, BiasDerivativeScratch<L>& s) {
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

// The recursive derivative. For column j on body bj and any body c of its subtree,
//   d(a_c)/d(qvel_j) = psi_j + S_j x v_c,   psi_j = (the column's acceleration on bj) - S_j x v_bj,
//   d(f_c)/d(qvel_j) = I_c psi_j + B_c S_j, B_c x = I_c (x x v_c) + x x* h_c + v_c x* (I_c x),
// so a subtree's force derivative is Ic psi_j + B S_j with Ic, B summed over the subtree once, and
//   D(i, j) = (Ic S_i) . psi_j + (B^T S_i) . S_j   for i in the subtree of j (B, Ic of body(i)),
//   D(a, j) = S_a . (Ic psi_j + B S_j)             for a an ancestor of j (B, Ic of body(j)).
template <class L>
void add_bias_velocity_derivative(const Model& model, const TreeLayout& layout, const Kinematics<L>& kin,
                                  const Velocities<L>& vel, const SpatialInertia<L>* composite, const L* qvel,
                                  double scale, L* lower, L* upper, BiasDerivativeScratch<L>& s) {
  if (!s.recursive) {
    add_bias_velocity_derivative_by_columns(model, layout, kin, vel, qvel, scale, lower, upper, s);
    return;
  }
  const L factor = splat<L>(scale);
  const L two = splat<L>(2.0);
  const int nb = model.nbody();
  for (int c = 1; c < nb; ++c) {
    const SpatialInertia<L>& I = kin.body_inertia[c];
    const Vec3<L>& w = vel.body_velocity[c].angular;
    const Vec3<L>& u = vel.body_velocity[c].linear;
    // M = J [w]x by columns (J e_k = column k of the symmetric rotational inertia)
    const Vec3<L> j0{I.ixx, I.ixy, I.ixz}, j1{I.ixy, I.iyy, I.iyz}, j2{I.ixz, I.iyz, I.izz};
    const Vec3<L> m0 = w.z * j1 - w.y * j2, m1 = w.x * j2 - w.z * j0, m2 = w.y * j0 - w.x * j1;
    // K11 = M + M^T + [h]x[u]x + [u]x[h]x = M + M^T + u h^T + h u^T - 2 (h . u) 1
    const Vec3<L>& h = I.h;
    const L hu = two * dot(h, u);
    SubtreeCoriolis<L>& k = s.subtree[c];
    k.kxx = two * (m0.x + u.x * h.x) - hu;
    k.kyy = two * (m1.y + u.y * h.y) - hu;
    k.kzz = two * (m2.z + u.z * h.z) - hu;
    k.kxy = m1.x + m0.y + u.x * h.y + h.x * u.y;
    k.kxz = m2.x + m0.z + u.x * h.z + h.x * u.z;
    k.kyz = m2.y + m1.z + u.y * h.z + h.y * u.z;
    k.p = cross(h, w) - I.mass * u;
    k.momentum = I * vel.body_velocity[c];
  }
  for (int c = nb - 1; c > 0; --c) {
    const int parent = model.body_parent[c];
    if (parent > 0) s.subtree[parent] += s.subtree[c];
  }
  for (int j = 0; j < model.nv; ++j) {
    const int bj = model.dof_body[j];
    const Motion<L>& S = kin.dof_axis[j];
    // the column's acceleration on its own body: its axis rate and the later dofs it feeds
    Motion<L> da = vel.dof_axis_rate[j];
    const int d1 = model.body_dof_start[bj] + model.body_dof_count[bj];
    for (int d = j + 1; d < d1; ++d)
      if (s.feeds[static_cast<size_t>(j) * model.nv + d]) da = da + qvel[d] * cross_motion(S, kin.dof_axis[d]);
    const Motion<L> sv = cross_motion(S, vel.body_velocity[bj]);
    const Motion<L> psi{da.angular - sv.angular, da.linear - sv.linear};
    s.psi[j] = psi;
    const SpatialInertia<L>& Ic = composite[bj];
    const SubtreeCoriolis<L>& k = s.subtree[bj];
    const Vec3<L>& a = S.angular;
    const Vec3<L>& l = S.linear;
    const Vec3<L> ka{k.kxx * a.x + k.kxy * a.y + k.kxz * a.z, k.kxy * a.x + k.kyy * a.y + k.kyz * a.z,
                     k.kxz * a.x + k.kyz * a.y + k.kzz * a.z};
    const Vec3<L>& tau = k.momentum.torque;
    const Vec3<L>& f = k.momentum.force;
    const Vec3<L> at = cross(a, tau);
    // B S = [-K11 a + a x tau + l x (f + p); a x (f - p)]
    const Force<L> bs{at - ka + cross(l, f + k.p), cross(a, f - k.p)};
    // B^T S = [-K11 a - a x tau + (f - p) x l; (f + p) x a]
    s.row_coriolis[j] = Force<L>{cross(f - k.p, l) - ka - at, cross(f + k.p, a)};
    s.inertia_axis[j] = Ic * S;
    s.column_force[j] = Ic * psi + bs;
  }
  for (int i = 0; i < model.nv; ++i) {
    const int start = layout.row_start[i];
    const int* cols = layout.row_dofs.data() + start;
    const Force<L>& fi = s.inertia_axis[i];
    const Force<L>& wi = s.row_coriolis[i];
    const Force<L>& gi = s.column_force[i];
    lower[start] += factor * (dot(s.psi[i], fi) + dot(kin.dof_axis[i], wi));
    for (int p = 1; p < layout.row_length[i]; ++p) {
      const int j = cols[p];
      const Motion<L>& Sj = kin.dof_axis[j];
      lower[start + p] += factor * (dot(s.psi[j], fi) + dot(Sj, wi));
      upper[start + p] += factor * dot(Sj, gi);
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
                                                const Velocities<L>&, const SpatialInertia<L>*, const L*,       \
                                                double, L*, L*, BiasDerivativeScratch<L>&);                     \
  template void add_bias_velocity_derivative_by_columns<L>(const Model&, const TreeLayout&,                     \
                                                           const Kinematics<L>&, const Velocities<L>&,          \
                                                           const L*, double, L*, L*,                            \
                                                           BiasDerivativeScratch<L>&);                          \
  template void factorize_lu<L>(const TreeLayout&, L*, L*);                                                     \
  template void solve_lu<L>(const TreeLayout&, const L*, const L*, L*);
MPYR_INSTANTIATE(double)
MPYR_INSTANTIATE(FloatPack)
#undef MPYR_INSTANTIATE

}  // namespace mpyr::engine
