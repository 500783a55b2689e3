// Per-block intermediate quantities of one physics step (one lane block = one environment for the
// double path, FloatPack::size() environments for the float path). Allocated once per thread and
// reused; the stages fill them in order. Persistent state lives in BatchState, not here.
#pragma once

#include <vector>

#include "engine/model.hpp"
#include "engine/spatial.hpp"
#include "engine/tree_layout.hpp"

namespace mpyr::engine {

// Output of forward_kinematics: world frames of bodies and joints.
template <class L>
struct Kinematics {
  std::vector<Vec3<L>> body_pos;    // body frame origin (world)
  std::vector<Quat<L>> body_quat;   // body frame orientation (world)
  std::vector<Mat3<L>> body_rot;    // same as a matrix
  std::vector<Vec3<L>> body_com;    // centre of mass (world)
  std::vector<Vec3<L>> joint_anchor;  // world
  std::vector<Vec3<L>> joint_axis;    // world (hinge)
  std::vector<Vec3<L>> reference_point;  // per body: the spatial reference point c of its tree
  std::vector<SpatialInertia<L>> body_inertia;  // per body, about its reference point, world axes
  std::vector<Motion<L>> dof_axis;  // per dof: unit-speed spatial motion of the dof (cdof)

  void resize(const Model& m) {
    body_pos.resize(m.nbody());
    body_quat.resize(m.nbody());
    body_rot.resize(m.nbody());
    body_com.resize(m.nbody());
    joint_anchor.resize(m.njoint());
    joint_axis.resize(m.njoint());
    reference_point.resize(m.nbody());
    body_inertia.resize(m.nbody());
    dof_axis.resize(m.nv);
  }
};

// Output of body_velocities: spatial velocities and the time derivative of each dof axis.
template <class L>
struct Velocities {
  std::vector<Motion<L>> body_velocity;  // per body, at its reference point
  std::vector<Motion<L>> dof_axis_rate;  // per dof (cdof_dot)

  void resize(const Model& m) {
    body_velocity.resize(m.nbody());
    dof_axis_rate.resize(m.nv);
  }
};

}  // namespace mpyr::engine
