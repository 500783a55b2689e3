// Model: the immutable description shared by every environment of a batch (topology, inertia,
// joints, geoms, gains, contact filters). Flat arrays indexed by id, in the spirit of mjModel.
// Body 0 is the world; bodies are ordered so that parent[i] < i. Quaternions are (w, x, y, z).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mpyr::engine {

using Vec3d = std::array<double, 3>;
using Quatd = std::array<double, 4>;
using Mat3d = std::array<double, 9>;  // row-major

enum class JointType : std::uint8_t { Free = 0, Ball = 1, Hinge = 2 };
enum class GeomType : std::uint8_t { Plane = 0, Sphere = 1, Capsule = 2, Box = 3 };

inline int joint_qpos_count(JointType t) { return t == JointType::Free ? 7 : t == JointType::Ball ? 4 : 1; }
inline int joint_dof_count(JointType t) { return t == JointType::Free ? 6 : t == JointType::Ball ? 3 : 1; }
const char* to_string(JointType t);
const char* to_string(GeomType t);

struct Model {
  std::string name;
  std::string source_path;  // file the model was loaded from (for messages)

  // ---- options ----
  double timestep = 1.0 / 120.0;   // s
  // The file set it (<option timestep>): a simulator with another step config timestep refuses
  // the model rather than ignore the file's value.
  bool timestep_from_file = false;
  Vec3d gravity{0.0, 0.0, -9.81};  // m/s^2, world frame

  // ---- bodies (nbody, world included) ----
  std::vector<std::string> body_name;
  std::vector<int> body_parent;        // -1 for the world
  std::vector<int> body_depth;         // world 0, root bodies 1, ...
  std::vector<Vec3d> body_pos;         // frame origin in the parent frame (m)
  std::vector<Quatd> body_quat;        // frame orientation in the parent frame
  std::vector<double> body_mass;       // kg
  std::vector<Vec3d> body_com;         // centre of mass in the body frame (m)
  std::vector<Mat3d> body_inertia;     // full inertia about the com, body-frame axes (kg m^2)
  std::vector<Vec3d> body_principal_inertia;  // eigenvalues of body_inertia, sorted descending
  std::vector<int> body_joint_start, body_joint_count;
  std::vector<int> body_dof_start, body_dof_count;
  std::vector<int> body_geom_start, body_geom_count;

  // ---- joints ----
  std::vector<std::string> joint_name;
  std::vector<JointType> joint_type;
  std::vector<int> joint_body;
  std::vector<Vec3d> joint_pos;        // anchor in the body frame (m)
  std::vector<Vec3d> joint_axis;       // unit axis in the body frame (hinge)
  std::vector<int> joint_qpos_adr, joint_dof_adr;
  std::vector<bool> joint_limited;
  std::vector<std::array<double, 2>> joint_range;  // rad
  std::vector<double> joint_stiffness; // passive spring towards qpos0 (N m/rad)
  std::vector<std::vector<double>> joint_user;  // MJCF `user` numbers, verbatim
  // PD actuation of hinges (from user[0], user[1], user[3] by default; see humanoid docs)
  std::vector<double> joint_kp;        // N m / rad
  std::vector<double> joint_kd;        // N m s / rad
  std::vector<double> joint_torque_limit;  // N m, <= 0 means unlimited

  // ---- degrees of freedom (nv) ----
  std::vector<int> dof_body, dof_joint;
  std::vector<int> dof_parent;         // previous dof on the path to the root, -1 if none
  std::vector<int> dof_depth;          // number of dofs on the path to the root, itself included
  std::vector<double> dof_armature;    // kg m^2 (or kg)
  std::vector<double> dof_damping;     // passive viscous damping

  // ---- geoms ----
  std::vector<std::string> geom_name;
  std::vector<GeomType> geom_type;
  std::vector<int> geom_body;
  std::vector<Vec3d> geom_pos;         // in the body frame
  std::vector<Quatd> geom_quat;        // in the body frame; capsule axis is local z
  std::vector<Vec3d> geom_size;        // sphere (r), capsule (r, half length), box (half sizes), plane (x, y half extents)
  std::vector<Vec3d> geom_friction;    // sliding, torsional, rolling
  std::vector<int> geom_contype, geom_conaffinity, geom_condim;
  std::vector<double> geom_margin;     // m
  std::vector<double> geom_mass;       // kg (0 for massless geoms)
  std::vector<std::array<float, 4>> geom_rgba;

  // ---- actuators (motors on joints) ----
  std::vector<std::string> actuator_name;
  std::vector<int> actuator_joint;
  std::vector<double> actuator_gear;

  // ---- contact filters ----
  std::vector<std::pair<int, int>> contact_exclude;  // body pairs (smaller id first)

  // ---- sizes and reference configuration ----
  int nq = 0, nv = 0;
  std::vector<double> qpos0;           // nq

  int nbody() const { return static_cast<int>(body_name.size()); }
  int njoint() const { return static_cast<int>(joint_name.size()); }
  int ngeom() const { return static_cast<int>(geom_name.size()); }
  int nu() const { return static_cast<int>(actuator_name.size()); }

  int find_body(const std::string& n) const;   // -1 when absent
  int find_joint(const std::string& n) const;  // -1 when absent
  double total_mass() const;
  bool is_excluded(int body_a, int body_b) const;
  // True for a dof measured in metres (a free joint's translation), false for an angle.
  bool dof_is_linear(int dof) const {
    const int j = dof_joint[dof];
    return joint_type[j] == JointType::Free && dof - joint_dof_adr[j] < 3;
  }

  // Fills the derived arrays (depths, dof tree, qpos0, body_principal_inertia) from the primary
  // ones and checks consistency; throws std::runtime_error naming the offending element.
  void finalize();
};

}  // namespace mpyr::engine
