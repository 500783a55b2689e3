// Scenes from several MJCF files: a base model (e.g. the humanoid with its floor) and object
// models (e.g. a strike target) whose bodies, joints, geoms, actuators and contact exclusions are
// appended after the base's, so every index of the base model stays what it was (the humanoid's
// qpos, dofs and actuators come first, the objects' after them). Each object file is read with
// its own compiler settings and defaults, exactly as it would load alone.
#pragma once

#include <string>
#include <vector>

#include "engine/model.hpp"

namespace mpyr::engine {

// base + object. Throws std::invalid_argument naming both files when a name of the object
// (body, joint, geom, actuator) is taken in the base, when the object has geoms on the world body
// (a second floor: give world geoms to the base), or when its timestep or gravity differ from the
// base's (the scene has one of each).
Model compose(const Model& base, const Model& object);

// load_mjcf(base) composed with load_mjcf(object) for each object in order; the scene's
// source_path lists the files ("base + object + ...").
Model load_scene(const std::string& base, const std::vector<std::string>& objects);

}  // namespace mpyr::engine
