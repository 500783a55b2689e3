// Stage 1 of step(): forward kinematics. From generalized positions to world frames of bodies and
// joints, world-axis body inertias about each tree's reference point, and dof motion axes.
#pragma once

#include "engine/block_data.hpp"

namespace mpyr::engine {

// qpos: nq lane values. Follows MuJoCo's conventions: free joint qpos = (position, quaternion),
// hinge angles relative to qpos0, joints of one body applied in order about their anchors.
template <class L>
void forward_kinematics(const Model& model, const TreeLayout& layout, const L* qpos, Kinematics<L>& out);

// Spatial velocity of every body and the rate of change of each dof axis (needs forward_kinematics).
template <class L>
void body_velocities(const Model& model, const Kinematics<L>& kin, const L* qvel, Velocities<L>& out);

}  // namespace mpyr::engine
