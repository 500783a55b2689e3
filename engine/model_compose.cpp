// Appending an object model's elements to a base model.
#include "engine/model_compose.hpp"

#include <set>
#include <stdexcept>

#include "engine/mjcf_loader.hpp"

namespace mpyr::engine {
namespace {

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from, size_t first = 0) {
  to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(first), from.end());
}

void check_names(const std::vector<std::string>& base, const std::vector<std::string>& object,
                 const char* what, size_t first, const std::string& files) {
  const std::set<std::string> taken(base.begin(), base.end());
  for (size_t i = first; i < object.size(); ++i)
    if (!object[i].empty() && taken.count(object[i]))
      throw std::invalid_argument(files + ": the object's " + what + " '" + object[i] +
                                  "' is already a " + what + " of the base model");
}

}  // namespace

Model compose(const Model& base, const Model& object) {
  const std::string files = base.source_path + " + " + object.source_path;
  if (object.timestep != base.timestep || object.gravity != base.gravity)
    throw std::invalid_argument(files + ": the object's timestep or gravity differ from the base "
                                "model's (a scene has one of each; leave <option> to the base)");
  for (int g = 0; g < object.ngeom(); ++g)
    if (object.geom_body[static_cast<size_t>(g)] == 0)
      throw std::invalid_argument(files + ": the object's geom '" +
                                  object.geom_name[static_cast<size_t>(g)] +
                                  "' is on the world body (world geoms belong to the base model)");
  check_names(base.body_name, object.body_name, "body", 1, files);
  check_names(base.joint_name, object.joint_name, "joint", 0, files);
  check_names(base.geom_name, object.geom_name, "geom", 0, files);
  check_names(base.actuator_name, object.actuator_name, "actuator", 0, files);

  Model scene = base;
  scene.source_path = files;
  scene.timestep_from_file = base.timestep_from_file || object.timestep_from_file;
  const int body_offset = base.nbody() - 1, joint_offset = base.njoint();
  const auto body = [&](int b) { return b == 0 ? 0 : b + body_offset; };
  // bodies, world (0) excluded
  append(scene.body_name, object.body_name, 1);
  for (int b = 1; b < object.nbody(); ++b)
    scene.body_parent.push_back(body(object.body_parent[static_cast<size_t>(b)]));
  append(scene.body_pos, object.body_pos, 1);
  append(scene.body_quat, object.body_quat, 1);
  append(scene.body_mass, object.body_mass, 1);
  append(scene.body_com, object.body_com, 1);
  append(scene.body_inertia, object.body_inertia, 1);
  // joints and dofs
  append(scene.joint_name, object.joint_name);
  append(scene.joint_type, object.joint_type);
  for (const int b : object.joint_body) scene.joint_body.push_back(body(b));
  append(scene.joint_pos, object.joint_pos);
  append(scene.joint_axis, object.joint_axis);
  append(scene.joint_limited, object.joint_limited);
  append(scene.joint_range, object.joint_range);
  append(scene.joint_stiffness, object.joint_stiffness);
  append(scene.joint_user, object.joint_user);
  append(scene.joint_kp, object.joint_kp);
  append(scene.joint_kd, object.joint_kd);
  append(scene.joint_torque_limit, object.joint_torque_limit);
  append(scene.dof_armature, object.dof_armature);
  append(scene.dof_damping, object.dof_damping);
  // geoms
  append(scene.geom_name, object.geom_name);
  append(scene.geom_type, object.geom_type);
  for (const int b : object.geom_body) scene.geom_body.push_back(body(b));
  append(scene.geom_pos, object.geom_pos);
  append(scene.geom_quat, object.geom_quat);
  append(scene.geom_size, object.geom_size);
  append(scene.geom_friction, object.geom_friction);
  append(scene.geom_contype, object.geom_contype);
  append(scene.geom_conaffinity, object.geom_conaffinity);
  append(scene.geom_condim, object.geom_condim);
  append(scene.geom_margin, object.geom_margin);
  append(scene.geom_mass, object.geom_mass);
  append(scene.geom_rgba, object.geom_rgba);
  // actuators and contact exclusions
  append(scene.actuator_name, object.actuator_name);
  for (const int j : object.actuator_joint) scene.actuator_joint.push_back(j + joint_offset);
  append(scene.actuator_gear, object.actuator_gear);
  for (const auto& [a, b] : object.contact_exclude)
    scene.contact_exclude.emplace_back(body(a), body(b));
  scene.finalize();
  return scene;
}

Model load_scene(const std::string& base, const std::vector<std::string>& objects) {
  Model scene = load_mjcf(base);
  for (const std::string& object : objects) scene = compose(scene, load_mjcf(object));
  return scene;
}

}  // namespace mpyr::engine
