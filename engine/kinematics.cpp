// Forward kinematics and body velocities, written once over the lane type.
#include "engine/kinematics.hpp"

namespace mpyr::engine {

namespace {

template <class L>
Mat3<L> splat_mat(const Mat3d& m) {
  Mat3<L> r;
  for (int k = 0; k < 9; ++k) r.m[k] = splat<L>(m[k]);
  return r;
}

// R * A * R^T for a symmetric body-frame matrix A.
template <class L>
Mat3<L> rotate_inertia(const Mat3<L>& r, const Mat3d& a) {
  Mat3<L> ra;  // R * A
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      ra.m[3 * i + j] = r.m[3 * i] * splat<L>(a[j]) + r.m[3 * i + 1] * splat<L>(a[3 + j]) +
                        r.m[3 * i + 2] * splat<L>(a[6 + j]);
  Mat3<L> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.m[3 * i + j] = ra.m[3 * i] * r.m[3 * j] + ra.m[3 * i + 1] * r.m[3 * j + 1] +
                         ra.m[3 * i + 2] * r.m[3 * j + 2];
  return out;
}

}  // namespace

template <class L>
void forward_kinematics(const Model& model, const TreeLayout& layout, const L* qpos, Kinematics<L>& out) {
  const int nb = model.nbody();
  const L zero = splat<L>(0.0);
  out.body_pos[0] = {zero, zero, zero};
  out.body_quat[0] = {splat<L>(1.0), zero, zero, zero};
  for (int b = 1; b < nb; ++b) {
    const int parent = model.body_parent[b];
    Vec3<L> pos = out.body_pos[parent] + rotate(out.body_quat[parent], splat3<L>(model.body_pos[b].data()));
    Quat<L> quat = out.body_quat[parent] * splat_quat<L>(model.body_quat[b].data());
    const int j0 = model.body_joint_start[b];
    for (int j = j0; j < j0 + model.body_joint_count[b]; ++j) {
      const int a = model.joint_qpos_adr[j];
      switch (model.joint_type[j]) {
        case JointType::Free:
          pos = {qpos[a], qpos[a + 1], qpos[a + 2]};
          quat = normalized(Quat<L>{qpos[a + 3], qpos[a + 4], qpos[a + 5], qpos[a + 6]});
          out.joint_anchor[j] = pos;
          out.joint_axis[j] = splat3<L>(0.0, 0.0, 1.0);
          break;
        case JointType::Ball:
        case JointType::Hinge: {
          const Vec3<L> local_anchor = splat3<L>(model.joint_pos[j].data());
          const Vec3<L> anchor = rotate(quat, local_anchor) + pos;
          out.joint_anchor[j] = anchor;
          Quat<L> local_rotation;
          if (model.joint_type[j] == JointType::Hinge) {
            const Vec3<L> axis = splat3<L>(model.joint_axis[j].data());
            out.joint_axis[j] = rotate(quat, axis);
            local_rotation = axis_angle(axis, qpos[a] - splat<L>(model.qpos0[a]));
          } else {
            out.joint_axis[j] = splat3<L>(0.0, 0.0, 1.0);
            local_rotation = normalized(Quat<L>{qpos[a], qpos[a + 1], qpos[a + 2], qpos[a + 3]});
          }
          quat = quat * local_rotation;
          pos = anchor - rotate(quat, local_anchor);  // rotation about the anchor
          break;
        }
      }
    }
    out.body_quat[b] = normalized(quat);
    out.body_pos[b] = pos;
  }

  for (int b = 0; b < nb; ++b) {
    out.body_rot[b] = to_matrix(out.body_quat[b]);
    out.body_com[b] = out.body_pos[b] + mul(out.body_rot[b], splat3<L>(model.body_com[b].data()));
    out.reference_point[b] = out.body_pos[layout.body_root[b]];
    const Mat3<L> inertia_world = rotate_inertia(out.body_rot[b], model.body_inertia[b]);
    out.body_inertia[b] = spatial_inertia(splat<L>(model.body_mass[b]), out.body_com[b] - out.reference_point[b],
                                          inertia_world);
  }

  // dof motion axes at the reference point: [axis; axis x (c - anchor)]
  for (int d = 0; d < model.nv; ++d) {
    const int b = model.dof_body[d];
    const int j = model.dof_joint[d];
    const int k = d - model.joint_dof_adr[j];
    const Vec3<L> c = out.reference_point[b];
    const L zero_l = splat<L>(0.0), one = splat<L>(1.0);
    switch (model.joint_type[j]) {
      case JointType::Free:
        if (k < 3) {
          Vec3<L> e{zero_l, zero_l, zero_l};
          if (k == 0) e.x = one;
          if (k == 1) e.y = one;
          if (k == 2) e.z = one;
          out.dof_axis[d] = {{zero_l, zero_l, zero_l}, e};
          break;
        }
        [[fallthrough]];
      case JointType::Ball: {
        // rotational dofs of free and ball joints use the body's local axes (MuJoCo convention)
        const int axis_index = model.joint_type[j] == JointType::Free ? k - 3 : k;
        const Vec3<L> axis = column(out.body_rot[b], axis_index);
        out.dof_axis[d] = {axis, cross(axis, c - out.joint_anchor[j])};
        break;
      }
      case JointType::Hinge: {
        const Vec3<L> axis = out.joint_axis[j];
        out.dof_axis[d] = {axis, cross(axis, c - out.joint_anchor[j])};
        break;
      }
    }
  }
}

template <class L>
void body_velocities(const Model& model, const Kinematics<L>& kin, const L* qvel, Velocities<L>& out) {
  out.body_velocity[0] = zero_motion<L>();
  for (int b = 1; b < model.nbody(); ++b) {
    Motion<L> v = out.body_velocity[model.body_parent[b]];
    const int d0 = model.body_dof_start[b];
    const int d1 = d0 + model.body_dof_count[b];
    for (int d = d0; d < d1; ++d) {
      const JointType type = model.joint_type[model.dof_joint[d]];
      const int k = d - model.joint_dof_adr[model.dof_joint[d]];
      if (type == JointType::Free && k < 3) {
        // translation axes are constant; rotations see the velocity including the translation
        out.dof_axis_rate[d] = zero_motion<L>();
        if (k == 2) v = v + qvel[d - 2] * kin.dof_axis[d - 2] + qvel[d - 1] * kin.dof_axis[d - 1] + qvel[d] * kin.dof_axis[d];
        continue;
      }
      const bool multi_dof_rotation = type == JointType::Ball || type == JointType::Free;
      out.dof_axis_rate[d] = cross_motion(v, kin.dof_axis[d]);
      if (!multi_dof_rotation) {
        v = v + qvel[d] * kin.dof_axis[d];
      } else {
        // the three rotational dofs of a ball share the velocity before the joint
        const int first_rot = model.joint_dof_adr[model.dof_joint[d]] + (type == JointType::Free ? 3 : 0);
        if (d == first_rot + 2) {
          v = v + qvel[d - 2] * kin.dof_axis[d - 2] + qvel[d - 1] * kin.dof_axis[d - 1] + qvel[d] * kin.dof_axis[d];
        }
      }
    }
    out.body_velocity[b] = v;
  }
}

template void forward_kinematics<double>(const Model&, const TreeLayout&, const double*, Kinematics<double>&);
template void forward_kinematics<FloatPack>(const Model&, const TreeLayout&, const FloatPack*, Kinematics<FloatPack>&);
template void body_velocities<double>(const Model&, const Kinematics<double>&, const double*, Velocities<double>&);
template void body_velocities<FloatPack>(const Model&, const Kinematics<FloatPack>&, const FloatPack*,
                                         Velocities<FloatPack>&);

}  // namespace mpyr::engine
