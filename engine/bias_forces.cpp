// RNE over the lane type: body accelerations root to leaf (world acceleration = -gravity), body
// forces f = I a + v x* (I v), accumulated leaf to root and projected on the dof axes.
#include "engine/bias_forces.hpp"

#include <vector>

namespace mpyr::engine {

template <class L>
void bias_forces(const Model& model, const Kinematics<L>& kin, const Velocities<L>& vel, const L* qvel,
                 Force<L>* body_force, L* bias) {
  const int nb = model.nbody();
  // Accelerations are kept on the stack of the loop: only the parent's is needed.
  thread_local std::vector<Motion<L>> acceleration;
  acceleration.resize(nb);
  const L zero = splat<L>(0.0);
  acceleration[0] = {{zero, zero, zero}, -splat3<L>(model.gravity.data())};
  body_force[0] = zero_force<L>();
  for (int b = 1; b < nb; ++b) {
    Motion<L> a = acceleration[model.body_parent[b]];
    const int d0 = model.body_dof_start[b];
    for (int d = d0; d < d0 + model.body_dof_count[b]; ++d) a = a + qvel[d] * vel.dof_axis_rate[d];
    acceleration[b] = a;
    const Motion<L>& v = vel.body_velocity[b];
    body_force[b] = kin.body_inertia[b] * a + cross_force(v, kin.body_inertia[b] * v);
  }
  for (int b = nb - 1; b > 0; --b) {
    const int parent = model.body_parent[b];
    if (parent > 0) body_force[parent] += body_force[b];
  }
  for (int d = 0; d < model.nv; ++d) bias[d] = dot(kin.dof_axis[d], body_force[model.dof_body[d]]);
}

template void bias_forces<double>(const Model&, const Kinematics<double>&, const Velocities<double>&,
                                  const double*, Force<double>*, double*);
template void bias_forces<FloatPack>(const Model&, const Kinematics<FloatPack>&, const Velocities<FloatPack>&,
                                     const FloatPack*, Force<FloatPack>*, FloatPack*);

}  // namespace mpyr::engine
