// Contact solve over the lane type. Rows of slots beyond the block's largest contact count are
// skipped (a uniform bound); inactive rows in a lane have zero Jacobian and zero impulse.
#include "engine/contact_solver.hpp"

#include <algorithm>


namespace mpyr::engine {

template <class L>
void ContactScratch<L>::reserve(const Model& model, int max_contacts) {
  if (max_contacts <= capacity) return;
  capacity = max_contacts;
  const size_t rows = 3 * static_cast<size_t>(max_contacts);
  jacobian.resize(rows * model.nv);
  response.resize(rows * model.nv);
  delassus.resize(rows * rows);
  rhs.resize(rows);
  impulse.resize(rows);
  inverse_diagonal.resize(rows);
  regulariser.resize(rows);
  coefficient.resize(model.nv);
  inverse_sqrt_pivot.resize(model.nv);
  moves.resize(model.nv);
  slot_dofs.resize(max_contacts);
  for (auto& d : slot_dofs) d.reserve(model.nv);
}

namespace {

// coefficient[j] = (dof j moves body_b) - (dof j moves body_a), per lane; moves[j] = 1 where dof j
// moves either body (the union of the two root paths, closed under "ancestor of").
inline void dof_coefficients(const TreeLayout& layout, double body_a_id, double body_b_id, double* coefficient,
                             double* moves) {
  const int body_a = static_cast<int>(body_a_id), body_b = static_cast<int>(body_b_id);
  const std::uint32_t* bits_a = layout.body_dof_bits.data() + static_cast<size_t>(body_a) * layout.dof_words;
  const std::uint32_t* bits_b = layout.body_dof_bits.data() + static_cast<size_t>(body_b) * layout.dof_words;
  for (int j = 0; j < layout.nv; ++j) {
    const int ba = (bits_a[j / 32] >> (j % 32)) & 1u, bb = (bits_b[j / 32] >> (j % 32)) & 1u;
    coefficient[j] = static_cast<double>(bb - ba);
    moves[j] = static_cast<double>(bb | ba);
  }
}

inline void dof_coefficients(const TreeLayout& layout, const FloatPack& body_a_id, const FloatPack& body_b_id,
                             FloatPack* coefficient, FloatPack* moves) {
  const IntPack body_a = stdx::static_simd_cast<IntPack>(body_a_id);
  const IntPack body_b = stdx::static_simd_cast<IntPack>(body_b_id);
  const int words = layout.dof_words;
  const std::uint32_t* bits = layout.body_dof_bits.data();
  for (int w = 0; w < words; ++w) {
    const IntPack wa([&](auto i) { return static_cast<std::int32_t>(bits[body_a[i] * words + w]); });
    const IntPack wb([&](auto i) { return static_cast<std::int32_t>(bits[body_b[i] * words + w]); });
    const int end = std::min(layout.nv, 32 * (w + 1));
    for (int j = 32 * w; j < end; ++j) {
      const IntPack bit_b = (wb >> (j % 32)) & 1, bit_a = (wa >> (j % 32)) & 1;
      coefficient[j] = stdx::static_simd_cast<FloatPack>(bit_b - bit_a);
      moves[j] = stdx::static_simd_cast<FloatPack>(bit_b | bit_a);
    }
  }
}

// Two unit tangents completing the normal to a right-handed frame, branch-free.
template <class L>
void tangent_frame(const Vec3<L>& n, Vec3<L>& t1, Vec3<L>& t2) {
  // Cross with the world axis least aligned with n.
  const auto use_x = lane_abs(n.x) < splat<L>(0.57735);
  const Vec3<L> ref = select(use_x, splat3<L>(1.0, 0.0, 0.0), splat3<L>(0.0, 0.0, 1.0));
  Vec3<L> t = cross(n, ref);
  t = (splat<L>(1.0) / lane_sqrt(squared_norm(t))) * t;
  t1 = t;
  t2 = cross(n, t1);
}

}  // namespace

template <class L>
void solve_contacts(const Model& model, const TreeLayout& layout, const StepConfig& config,
                    const Kinematics<L>& kin, const ContactSet<L>& contacts, const L* factor, const L* qvel,
                    const L* qacc, int warm_slots, const L* warm_id, const L* warm_impulse, L* constraint_force,
                    L* impulse, L* contact_force_normal, ContactScratch<L>& s) {
  const int nv = model.nv;
  const int nc = contacts.max_count;
  const int rows = 3 * nc;
  const L zero = splat<L>(0.0), one = splat<L>(1.0);
  for (int j = 0; j < nv; ++j) constraint_force[j] = zero;
  if (nc == 0) return;
  s.reserve(model, nc);

  const double d = config.contact_impedance, tc = config.contact_timeconst, zeta = config.contact_dampratio;
  const L damping = splat<L>(2.0 / (d * tc));
  const L stiffness = splat<L>(1.0 / (d * d * tc * tc * zeta * zeta));
  const L impedance = splat<L>(d);
  const L regularisation = splat<L>((1.0 - d) / d);

  // Each slot's rows are nonzero only on the dofs that move one of its bodies in some lane of the
  // block. That set is closed under "ancestor of", so the half-solve L^-T J^T stays inside it too;
  // every loop below runs over it alone. Skipped terms are exact zeros in every lane, so results
  // do not depend on which other environments share the block.
  for (int k = 0; k < nc; ++k) {
    const ContactSlot<L>& c = contacts.slots[k];
    dof_coefficients(layout, c.body_a, c.body_b, s.coefficient.data(), s.moves.data());
    std::vector<int>& dofs = s.slot_dofs[k];
    dofs.clear();
    for (int j = 0; j < nv; ++j) {
      if (any_of(s.moves[j] * c.active != zero)) dofs.push_back(j);
    }
    Vec3<L> dir[3];
    dir[0] = c.normal;
    tangent_frame(c.normal, dir[1], dir[2]);
    for (int r = 0; r < 3; ++r) {
      L* jr = s.jacobian.data() + static_cast<size_t>(3 * k + r) * nv;
      for (int j = 0; j < nv; ++j) jr[j] = zero;
    }
    int current_root = -1;
    Vec3<L> arm_x_dir[3] = {{zero, zero, zero}, {zero, zero, zero}, {zero, zero, zero}};
    for (int j : dofs) {
      const int root = layout.body_root[model.dof_body[j]];
      if (root != current_root) {
        current_root = root;
        const Vec3<L> arm = c.position - kin.reference_point[model.dof_body[j]];
        for (int r = 0; r < 3; ++r) arm_x_dir[r] = cross(arm, dir[r]);
      }
      const Motion<L>& S = kin.dof_axis[j];
      const L coeff = s.coefficient[j] * c.active;
      for (int r = 0; r < 3; ++r) {
        s.jacobian[(3 * k + r) * nv + j] = coeff * (dot(S.linear, dir[r]) + dot(S.angular, arm_x_dir[r]));
      }
    }
  }

  // With M = L^T D L, A = J M^-1 J^T = W W^T for W^T = D^-1/2 L^-T J^T.
  for (int j = 0; j < nv; ++j) s.inverse_sqrt_pivot[j] = one / lane_sqrt(factor[layout.row_start[j]]);
  // The three rows of a slot share its dofs and go through the factor together, so each factor
  // entry is loaded once for three rows; every row sees the same operations in the same order
  // as it would alone.
  for (int k = 0; k < nc; ++k) {
    const std::vector<int>& dofs = s.slot_dofs[k];
    L* w0 = s.response.data() + static_cast<size_t>(3 * k) * nv;
    L* w1 = w0 + nv;
    L* w2 = w1 + nv;
    const L* j0 = s.jacobian.data() + static_cast<size_t>(3 * k) * nv;
    for (int j = 0; j < 3 * nv; ++j) w0[j] = j0[j];
    // Runs of the slot's dofs that form a chain (each the parent of the next, lo..hi) are solved
    // together: every entry of the run and every ancestor a above it collects the run's updates
    // in a register and is stored once, instead of once per dof of the run. An entry still
    // receives its updates from the dofs below it in descending order, as in the plain loop
    // "for d descending: for each ancestor e of d: w[e] -= L(d, e) w[d]", so the result is the same.
    for (int idx = static_cast<int>(dofs.size()) - 1; idx >= 0;) {
      const int hi = dofs[idx];
      int lo = hi;
      while (layout.follows_previous[lo] && idx - (hi - lo) - 1 >= 0 && dofs[idx - (hi - lo) - 1] == lo - 1) --lo;
      idx -= hi - lo + 1;
      // Row d of the factor holds L(d, d - 1), ..., L(d, lo) at positions 1 .. d - lo, then the
      // ancestors above the run at positions d - lo + 1 + q, the same list for every d of the run.
      // Entry x takes the updates of d = hi down to d_last, read at position d - base of row d.
      const auto update = [&](int x, int d_last, int base) {
        L t0 = w0[x], t1 = w1[x], t2 = w2[x];
        for (int d = hi; d >= d_last; --d) {
          const L entry = factor[layout.row_start[d] + (d - base)];
          t0 -= entry * w0[d];
          t1 -= entry * w1[d];
          t2 -= entry * w2[d];
        }
        w0[x] = t0;
        w1[x] = t1;
        w2[x] = t2;
      };
      for (int e = hi - 1; e >= lo; --e) update(e, e + 1, e);
      const int above = layout.row_length[lo] - 1;
      const int* ancestors = layout.row_dofs.data() + layout.row_start[lo] + 1;
      for (int q = 0; q < above; ++q) update(ancestors[q], lo, lo - 1 - q);
    }
    for (int j : dofs) {
      w0[j] *= s.inverse_sqrt_pivot[j];
      w1[j] *= s.inverse_sqrt_pivot[j];
      w2[j] *= s.inverse_sqrt_pivot[j];
    }
  }
  // A = W W^T over each row's slot dofs (W row r is zero outside them). The three rows of a slot
  // share its dofs, so they go together against four columns at a time: twelve independent
  // accumulators hide the FMA latency and each loaded value feeds three or four products. Each
  // entry is still one sum over the row's dofs in order, so the blocking does not change it.
  for (int k = 0; k < nc; ++k) {
    const std::vector<int>& dofs = s.slot_dofs[k];
    const int r0 = 3 * k;
    const L* w0 = s.response.data() + static_cast<size_t>(r0) * nv;
    const L* w1 = w0 + nv;
    const L* w2 = w1 + nv;
    const auto store = [&](int r, int c, const L& value) {
      s.delassus[r * rows + c] = value;
      s.delassus[c * rows + r] = value;
    };
    int c = 0;
    for (; c + 4 <= r0; c += 4) {
      const L* v0 = s.response.data() + static_cast<size_t>(c) * nv;
      const L* v1 = v0 + nv;
      const L* v2 = v1 + nv;
      const L* v3 = v2 + nv;
      L a[3][4] = {{zero, zero, zero, zero}, {zero, zero, zero, zero}, {zero, zero, zero, zero}};
      for (int j : dofs) {
        const L x[3] = {w0[j], w1[j], w2[j]};
        const L y[4] = {v0[j], v1[j], v2[j], v3[j]};
        for (int i = 0; i < 3; ++i)
          for (int q = 0; q < 4; ++q) a[i][q] += x[i] * y[q];
      }
      for (int i = 0; i < 3; ++i)
        for (int q = 0; q < 4; ++q) store(r0 + i, c + q, a[i][q]);
    }
    // The remaining columns of earlier slots and the slot's own 3 x 3 block, one column at a time.
    for (; c < r0 + 3; ++c) {
      const L* v = s.response.data() + static_cast<size_t>(c) * nv;
      L a0 = zero, a1 = zero, a2 = zero;
      for (int j : dofs) {
        a0 += w0[j] * v[j];
        a1 += w1[j] * v[j];
        a2 += w2[j] * v[j];
      }
      store(r0, c, a0);
      store(r0 + 1, c, a1);
      store(r0 + 2, c, a2);
    }
  }

  // Right-hand side: reference acceleration minus the unconstrained constraint acceleration.
  for (int k = 0; k < nc; ++k) {
    const ContactSlot<L>& c = contacts.slots[k];
    for (int r = 0; r < 3; ++r) {
      const int row = 3 * k + r;
      const L* jr = s.jacobian.data() + static_cast<size_t>(row) * nv;
      L velocity = zero, acceleration = zero;
      for (int j : s.slot_dofs[k]) {
        velocity += jr[j] * qvel[j];
        acceleration += jr[j] * qacc[j];
      }
      L reference = -damping * velocity;
      if (r == 0) reference -= stiffness * impedance * c.distance;
      s.rhs[row] = c.active * (reference - acceleration);
      const L diag = s.delassus[row * rows + row];
      s.regulariser[row] = regularisation * diag;
      const L denom = diag + s.regulariser[row];
      s.inverse_diagonal[row] = select(c.active > splat<L>(0.5), one / select(denom > zero, denom, one), zero);
      s.impulse[row] = zero;
    }
    // Warm start: the impulses of the previous step's slot with the same candidate id.
    if (config.warm_start) {
      const auto active = c.active > splat<L>(0.5);
      for (int m = 0; m < warm_slots; ++m) {
        const auto same = active && (warm_id[m] == c.id);
        for (int r = 0; r < 3; ++r) s.impulse[3 * k + r] = select(same, warm_impulse[3 * m + r], s.impulse[3 * k + r]);
      }
    }
  }

  // Projected Gauss-Seidel, contact by contact: normal row, tangent rows, cone projection.
  for (int sweep = 0; sweep < config.solver_iterations; ++sweep) {
    for (int k = 0; k < nc; ++k) {
      for (int r = 0; r < 3; ++r) {
        const int row = 3 * k + r;
        const L* a = s.delassus.data() + static_cast<size_t>(row) * rows;
        // Four partial sums (one accumulator would be bound by the FMA latency). Term c always
        // goes to partial c % 4, whatever the block's row count, so rows that other lanes add
        // only contribute exact zeros.
        L partial[4] = {s.regulariser[row] * s.impulse[row] - s.rhs[row], zero, zero, zero};
        int c = 0;
        for (; c + 4 <= rows; c += 4) {
          for (int q = 0; q < 4; ++q) partial[q] += a[c + q] * s.impulse[c + q];
        }
        for (; c < rows; ++c) partial[c % 4] += a[c] * s.impulse[c];
        const L residual = (partial[0] + partial[1]) + (partial[2] + partial[3]);
        L updated = s.impulse[row] - residual * s.inverse_diagonal[row];
        if (r == 0) updated = lane_max(updated, zero);
        s.impulse[row] = updated;
      }
      const L limit = contacts.slots[k].friction * s.impulse[3 * k];
      const L t1 = s.impulse[3 * k + 1], t2 = s.impulse[3 * k + 2];
      const L norm = lane_sqrt(t1 * t1 + t2 * t2);
      const L scale = select(norm > limit, limit / select(norm > zero, norm, one), one);
      s.impulse[3 * k + 1] = t1 * scale;
      s.impulse[3 * k + 2] = t2 * scale;
    }
  }

  for (int r = 0; r < rows; ++r) {
    const L* jr = s.jacobian.data() + static_cast<size_t>(r) * nv;
    const L f = s.impulse[r];
    for (int j : s.slot_dofs[r / 3]) constraint_force[j] += jr[j] * f;
  }
  for (int k = 0; k < nc; ++k) contact_force_normal[k] = s.impulse[3 * k];
  for (int r = 0; r < rows; ++r) impulse[r] = s.impulse[r];
}

template struct ContactScratch<double>;
template struct ContactScratch<FloatPack>;
template void solve_contacts<double>(const Model&, const TreeLayout&, const StepConfig&, const Kinematics<double>&,
                                     const ContactSet<double>&, const double*, const double*, const double*, int,
                                     const double*, const double*, double*, double*, double*,
                                     ContactScratch<double>&);
template void solve_contacts<FloatPack>(const Model&, const TreeLayout&, const StepConfig&,
                                        const Kinematics<FloatPack>&, const ContactSet<FloatPack>&,
                                        const FloatPack*, const FloatPack*, const FloatPack*, int,
                                        const FloatPack*, const FloatPack*, FloatPack*, FloatPack*, FloatPack*,
                                        ContactScratch<FloatPack>&);

}  // namespace mpyr::engine
