// Test support: converts a compiled MuJoCo model into our Model, so that our dynamics can be
// checked against MuJoCo independently of our MJCF loader. Header-only; tests only.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "engine/model.hpp"

namespace mpyr::testing {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

inline MjModelPtr load_mujoco(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) throw std::runtime_error("MuJoCo could not load " + path + ": " + error);
  return MjModelPtr(m);
}

inline engine::Model model_from_mujoco(const mjModel* m) {
  using namespace engine;
  Model out;
  out.source_path = "<mujoco>";
  out.timestep = m->opt.timestep;
  out.gravity = {m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]};
  for (int b = 0; b < m->nbody; ++b) {
    out.body_name.push_back(mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "");
    out.body_parent.push_back(b == 0 ? -1 : m->body_parentid[b]);
    out.body_pos.push_back({m->body_pos[3 * b], m->body_pos[3 * b + 1], m->body_pos[3 * b + 2]});
    out.body_quat.push_back({m->body_quat[4 * b], m->body_quat[4 * b + 1], m->body_quat[4 * b + 2], m->body_quat[4 * b + 3]});
    out.body_mass.push_back(m->body_mass[b]);
    out.body_com.push_back({m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]});
    mjtNum rot[9];
    mju_quat2Mat(rot, m->body_iquat + 4 * b);
    Mat3d inertia{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) inertia[3 * i + j] += rot[3 * i + k] * m->body_inertia[3 * b + k] * rot[3 * j + k];
    out.body_inertia.push_back(inertia);
  }
  for (int j = 0; j < m->njnt; ++j) {
    out.joint_name.push_back(mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : "");
    switch (m->jnt_type[j]) {
      case mjJNT_FREE: out.joint_type.push_back(JointType::Free); break;
      case mjJNT_BALL: out.joint_type.push_back(JointType::Ball); break;
      case mjJNT_HINGE: out.joint_type.push_back(JointType::Hinge); break;
      default: throw std::runtime_error("model_from_mujoco: slide joints are not supported");
    }
    out.joint_body.push_back(m->jnt_bodyid[j]);
    out.joint_pos.push_back({m->jnt_pos[3 * j], m->jnt_pos[3 * j + 1], m->jnt_pos[3 * j + 2]});
    out.joint_axis.push_back({m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]});
    out.joint_limited.push_back(m->jnt_limited[j] != 0);
    out.joint_range.push_back({m->jnt_range[2 * j], m->jnt_range[2 * j + 1]});
    out.joint_stiffness.push_back(m->jnt_stiffness[j]);
    std::vector<double> user(m->jnt_user + j * m->nuser_jnt, m->jnt_user + (j + 1) * m->nuser_jnt);
    out.joint_kp.push_back(user.size() > 0 ? user[0] : 0.0);
    out.joint_kd.push_back(user.size() > 1 ? user[1] : 0.0);
    out.joint_torque_limit.push_back(user.size() > 3 ? user[3] : 0.0);
    out.joint_user.push_back(std::move(user));
  }
  for (int g = 0; g < m->ngeom; ++g) {
    out.geom_name.push_back(mj_id2name(m, mjOBJ_GEOM, g) ? mj_id2name(m, mjOBJ_GEOM, g) : "");
    switch (m->geom_type[g]) {
      case mjGEOM_PLANE: out.geom_type.push_back(GeomType::Plane); break;
      case mjGEOM_SPHERE: out.geom_type.push_back(GeomType::Sphere); break;
      case mjGEOM_CAPSULE: out.geom_type.push_back(GeomType::Capsule); break;
      case mjGEOM_BOX: out.geom_type.push_back(GeomType::Box); break;
      default: throw std::runtime_error("model_from_mujoco: unsupported geom type");
    }
    out.geom_body.push_back(m->geom_bodyid[g]);
    out.geom_pos.push_back({m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]});
    out.geom_quat.push_back({m->geom_quat[4 * g], m->geom_quat[4 * g + 1], m->geom_quat[4 * g + 2], m->geom_quat[4 * g + 3]});
    out.geom_size.push_back({m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]});
    out.geom_friction.push_back({m->geom_friction[3 * g], m->geom_friction[3 * g + 1], m->geom_friction[3 * g + 2]});
    out.geom_contype.push_back(m->geom_contype[g]);
    out.geom_conaffinity.push_back(m->geom_conaffinity[g]);
    out.geom_condim.push_back(m->geom_condim[g]);
    out.geom_margin.push_back(m->geom_margin[g]);
    out.geom_mass.push_back(0.0);
    out.geom_rgba.push_back({m->geom_rgba[4 * g], m->geom_rgba[4 * g + 1], m->geom_rgba[4 * g + 2], m->geom_rgba[4 * g + 3]});
  }
  for (int u = 0; u < m->nu; ++u) {
    out.actuator_name.push_back(mj_id2name(m, mjOBJ_ACTUATOR, u) ? mj_id2name(m, mjOBJ_ACTUATOR, u) : "");
    out.actuator_joint.push_back(m->actuator_trnid[2 * u]);
    out.actuator_gear.push_back(m->actuator_gear[6 * u]);
  }
  for (int e = 0; e < m->nexclude; ++e) {
    const int a = m->exclude_signature[e] >> 16, b = m->exclude_signature[e] & 0xFFFF;
    out.contact_exclude.push_back({a, b});
  }
  out.finalize();
  out.dof_armature.assign(m->dof_armature, m->dof_armature + m->nv);
  out.dof_damping.assign(m->dof_damping, m->dof_damping + m->nv);
  for (int i = 0; i < m->nq; ++i) out.qpos0[i] = m->qpos0[i];
  return out;
}

}  // namespace mpyr::testing
