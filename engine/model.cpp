// Model helpers: derived arrays and consistency checks.
#include "engine/model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

namespace mpyr::engine {

const char* to_string(JointType t) {
  switch (t) {
    case JointType::Free: return "free";
    case JointType::Ball: return "ball";
    case JointType::Hinge: return "hinge";
  }
  return "?";
}

const char* to_string(GeomType t) {
  switch (t) {
    case GeomType::Plane: return "plane";
    case GeomType::Sphere: return "sphere";
    case GeomType::Capsule: return "capsule";
    case GeomType::Box: return "box";
  }
  return "?";
}

int Model::find_body(const std::string& n) const {
  auto it = std::find(body_name.begin(), body_name.end(), n);
  return it == body_name.end() ? -1 : static_cast<int>(it - body_name.begin());
}

int Model::find_joint(const std::string& n) const {
  auto it = std::find(joint_name.begin(), joint_name.end(), n);
  return it == joint_name.end() ? -1 : static_cast<int>(it - joint_name.begin());
}

double Model::total_mass() const {
  double m = 0.0;
  for (double b : body_mass) m += b;
  return m;
}

bool Model::is_excluded(int a, int b) const {
  const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
  return std::find(contact_exclude.begin(), contact_exclude.end(), key) != contact_exclude.end();
}

void Model::finalize() {
  const int nb = nbody();
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(source_path + ": model: " + what);
  };
  if (nb == 0 || body_parent[0] != -1) fail("body 0 must be the world");
  body_depth.assign(nb, 0);
  for (int b = 1; b < nb; ++b) {
    if (body_parent[b] < 0 || body_parent[b] >= b) fail("body '" + body_name[b] + "' is not ordered after its parent");
    body_depth[b] = body_depth[body_parent[b]] + 1;
  }

  // joints -> qpos / dof addresses, in body order
  body_joint_start.assign(nb, 0);
  body_joint_count.assign(nb, 0);
  body_dof_start.assign(nb, 0);
  body_dof_count.assign(nb, 0);
  const int nj = njoint();
  joint_qpos_adr.assign(nj, 0);
  joint_dof_adr.assign(nj, 0);
  for (int j = 1; j < nj; ++j) {
    if (joint_body[j] < joint_body[j - 1]) fail("joints must be listed in body order");
  }
  nq = 0;
  nv = 0;
  dof_body.clear();
  dof_joint.clear();
  for (int j = 0; j < nj; ++j) {
    joint_qpos_adr[j] = nq;
    joint_dof_adr[j] = nv;
    nq += joint_qpos_count(joint_type[j]);
    const int nd = joint_dof_count(joint_type[j]);
    for (int k = 0; k < nd; ++k) {
      dof_body.push_back(joint_body[j]);
      dof_joint.push_back(j);
    }
    nv += nd;
    if (joint_type[j] == JointType::Free && body_parent[joint_body[j]] != 0) {
      fail("free joint '" + joint_name[j] + "' must belong to a child of the world");
    }
  }
  for (int b = 0; b < nb; ++b) {
    body_joint_start[b] = nj;
    body_dof_start[b] = nv;
  }
  for (int j = nj - 1; j >= 0; --j) body_joint_start[joint_body[j]] = j;
  for (int j = 0; j < nj; ++j) body_joint_count[joint_body[j]]++;
  for (int d = nv - 1; d >= 0; --d) body_dof_start[dof_body[d]] = d;
  for (int d = 0; d < nv; ++d) body_dof_count[dof_body[d]]++;

  // dof tree: parent dof is the previous dof of the same body, else the last dof of the nearest
  // ancestor body that has dofs.
  dof_parent.assign(nv, -1);
  dof_depth.assign(nv, 1);
  for (int d = 0; d < nv; ++d) {
    const int b = dof_body[d];
    if (d > body_dof_start[b]) {
      dof_parent[d] = d - 1;
    } else {
      int a = body_parent[b];
      while (a > 0 && body_dof_count[a] == 0) a = body_parent[a];
      dof_parent[d] = (a > 0) ? body_dof_start[a] + body_dof_count[a] - 1 : -1;
    }
    dof_depth[d] = dof_parent[d] < 0 ? 1 : dof_depth[dof_parent[d]] + 1;
  }
  if (dof_armature.size() != static_cast<size_t>(nv)) dof_armature.assign(nv, 0.0);
  if (dof_damping.size() != static_cast<size_t>(nv)) dof_damping.assign(nv, 0.0);

  // geoms grouped by body
  const int ng = ngeom();
  body_geom_start.assign(nb, ng);
  body_geom_count.assign(nb, 0);
  for (int g = 1; g < ng; ++g) {
    if (geom_body[g] < geom_body[g - 1]) fail("geoms must be listed in body order");
  }
  for (int g = ng - 1; g >= 0; --g) body_geom_start[geom_body[g]] = g;
  for (int g = 0; g < ng; ++g) body_geom_count[geom_body[g]]++;

  // reference configuration: free joints take the body pose, hinges 0, balls identity
  qpos0.assign(nq, 0.0);
  for (int j = 0; j < nj; ++j) {
    const int a = joint_qpos_adr[j];
    if (joint_type[j] == JointType::Free) {
      const int b = joint_body[j];
      for (int k = 0; k < 3; ++k) qpos0[a + k] = body_pos[b][k];
      for (int k = 0; k < 4; ++k) qpos0[a + 3 + k] = body_quat[b][k];
    } else if (joint_type[j] == JointType::Ball) {
      qpos0[a] = 1.0;
    }
  }

  body_principal_inertia.assign(nb, Vec3d{0, 0, 0});
  for (int b = 0; b < nb; ++b) {
    Eigen::Matrix3d inertia;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) inertia(r, c) = body_inertia[b][3 * r + c];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    const Eigen::Vector3d values = eig.eigenvalues();  // ascending
    body_principal_inertia[b] = {values[2], values[1], values[0]};
  }

  for (auto& pair : contact_exclude) {
    if (pair.first > pair.second) std::swap(pair.first, pair.second);
  }
}

}  // namespace mpyr::engine
