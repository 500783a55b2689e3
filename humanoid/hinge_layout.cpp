// HingeLayout::build: looks every SMPL body up by name and requires three hinges along its local
// x, y and z axes in that order, because the hinge decomposition (hinge_angles.hpp) relies on it.
#include "humanoid/hinge_layout.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mpyr::humanoid {

HingeLayout HingeLayout::build(const engine::Model& model) {
  HingeLayout layout;
  const auto fail = [&](const std::string& what) { throw std::invalid_argument(model.source_path + ": " + what); };
  for (int j = 0; j < kSmplJointCount; ++j) {
    const std::string name = kSmplJointNames[static_cast<std::size_t>(j)];
    const int b = model.find_body(name);
    if (b < 0) fail("expected an SMPL body '" + name + "', found none");
    layout.body[static_cast<std::size_t>(j)] = b;
    const int first = model.body_joint_start[static_cast<std::size_t>(b)];
    const int count = model.body_joint_count[static_cast<std::size_t>(b)];
    if (j == 0) {
      if (count != 1 || model.joint_type[static_cast<std::size_t>(first)] != engine::JointType::Free)
        fail("expected the Pelvis to have one free joint, found " + std::to_string(count) + " joints");
      layout.root_qpos = model.joint_qpos_adr[static_cast<std::size_t>(first)];
      layout.root_dof = model.joint_dof_adr[static_cast<std::size_t>(first)];
      continue;
    }
    if (count != 3) fail("expected body '" + name + "' to have 3 hinges (x, y, z), found " + std::to_string(count) + " joints");
    for (int axis = 0; axis < 3; ++axis) {
      const auto jt = static_cast<std::size_t>(first + axis);
      const auto& a = model.joint_axis[jt];
      bool along_axis = model.joint_type[jt] == engine::JointType::Hinge;
      for (int k = 0; k < 3; ++k) along_axis = along_axis && std::abs(a[static_cast<std::size_t>(k)] - (k == axis ? 1.0 : 0.0)) < 1e-9;
      if (!along_axis)
        fail("expected joint " + std::to_string(axis + 1) + " of body '" + name + "' ('" + model.joint_name[jt] +
             "') to be a hinge about local " + "xyz"[axis] + ", found another joint");
      const auto h = static_cast<std::size_t>(3 * (j - 1) + axis);
      layout.qpos[h] = model.joint_qpos_adr[jt];
      layout.dof[h] = model.joint_dof_adr[jt];
      layout.actuator[h] = -1;
      for (int u = 0; u < model.nu(); ++u)
        if (model.actuator_joint[static_cast<std::size_t>(u)] == first + axis) layout.actuator[h] = u;
      const bool limited = model.joint_limited[jt];
      layout.range_lower[h] = limited ? model.joint_range[jt][0] : -std::numeric_limits<double>::infinity();
      layout.range_upper[h] = limited ? model.joint_range[jt][1] : std::numeric_limits<double>::infinity();
    }
  }
  return layout;
}

}  // namespace mpyr::humanoid
