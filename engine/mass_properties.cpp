// Geom and body mass properties with MuJoCo 2.2.2's formulas (see mass_properties.hpp).
// The capsule is a cylinder plus two hemispheres; the hemisphere terms are MuJoCo's, which treat
// each hemisphere as half a solid sphere displaced along the axis, so that our bodies carry
// exactly the inertia an mjModel of the same file carries.
#include "engine/mass_properties.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace mpyr::engine {

namespace {
// MuJoCo's smallest meaningful mass (mjMINVAL).
constexpr double kMinMass = 1e-15;
}  // namespace

double geom_volume(GeomType type, const Vec3d& size) {
  constexpr double pi = std::numbers::pi;
  switch (type) {
    case GeomType::Sphere:
      return 4.0 * pi * size[0] * size[0] * size[0] / 3.0;
    case GeomType::Capsule: {
      const double radius = size[0];
      const double cylinder_height = 2.0 * size[1];
      return pi * (radius * radius * cylinder_height + 4.0 * radius * radius * radius / 3.0);
    }
    case GeomType::Box:
      return 8.0 * size[0] * size[1] * size[2];
    case GeomType::Plane:
      return 0.0;
  }
  return 0.0;
}

Vec3d geom_principal_inertia(GeomType type, const Vec3d& size, double mass) {
  switch (type) {
    case GeomType::Sphere: {
      const double moment = 2.0 * mass * size[0] * size[0] / 5.0;
      return {moment, moment, moment};
    }
    case GeomType::Capsule: {
      const double radius = size[0];
      const double height = 2.0 * size[1];  // of the cylinder part
      // The two end caps together make one sphere; mass splits by volume.
      const double sphere_mass = mass * 4.0 * radius / (4.0 * radius + 3.0 * height);
      const double cylinder_mass = mass - sphere_mass;
      const double cylinder_transverse =
          cylinder_mass * (3.0 * radius * radius + height * height) / 12.0;
      const double cylinder_axial = cylinder_mass * radius * radius / 2.0;
      const double sphere_moment = 2.0 * sphere_mass * radius * radius / 5.0;
      // Displacement of the caps to the cylinder ends, as MuJoCo 2.2.2 accounts for it.
      const double cap_offset = sphere_mass * height * (3.0 * radius + 2.0 * height) / 8.0;
      const double transverse = cylinder_transverse + sphere_moment + cap_offset;
      return {transverse, transverse, cylinder_axial + sphere_moment};
    }
    case GeomType::Box: {
      const double x2 = size[0] * size[0], y2 = size[1] * size[1], z2 = size[2] * size[2];
      return {mass * (y2 + z2) / 3.0, mass * (x2 + z2) / 3.0, mass * (x2 + y2) / 3.0};
    }
    case GeomType::Plane:
      return {0.0, 0.0, 0.0};
  }
  return {0.0, 0.0, 0.0};
}

Quatd quat_from_z_to(const Vec3d& direction) {
  // axis = z x direction
  Vec3d axis{-direction[1], direction[0], 0.0};
  const double sin_norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1]);
  if (sin_norm < 1e-10) {
    // (anti)parallel to z: any perpendicular axis works; MuJoCo picks +x.
    axis = {1.0, 0.0, 0.0};
  } else {
    axis = {axis[0] / sin_norm, axis[1] / sin_norm, 0.0};
  }
  const double angle = std::atan2(sin_norm, direction[2]);
  const double s = std::sin(angle / 2.0);
  return {std::cos(angle / 2.0), axis[0] * s, axis[1] * s, axis[2] * s};
}

FromtoFrame fromto_frame(const std::array<double, 6>& fromto) {
  FromtoFrame frame;
  // MuJoCo 2.2.2 points local +z from the second point to the first (checked against
  // mj_loadXML); a capsule is symmetric, but geom_quat must agree with MuJoCo's.
  const Vec3d direction{fromto[0] - fromto[3], fromto[1] - fromto[4], fromto[2] - fromto[5]};
  for (int k = 0; k < 3; ++k) frame.pos[k] = 0.5 * (fromto[k] + fromto[k + 3]);
  frame.quat = quat_from_z_to(direction);
  frame.half_length = 0.5 * std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
                                      direction[2] * direction[2]);
  return frame;
}

Mat3d quat_to_matrix(const Quatd& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

Mat3d rotate_principal_inertia(const Quatd& frame_quat, const Vec3d& principal) {
  const Mat3d r = quat_to_matrix(frame_quat);
  Mat3d out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 3; ++k) sum += r[3 * i + k] * principal[k] * r[3 * j + k];
      out[3 * i + j] = sum;
    }
  return out;
}

BodyMassProperties combine_mass_elements(const std::vector<MassElement>& elements) {
  BodyMassProperties body;
  if (elements.empty()) return body;
  if (elements.size() == 1) {
    const MassElement& e = elements[0];
    body.mass = e.mass;
    body.com = e.pos;
    body.inertia = rotate_principal_inertia(e.quat, e.principal_inertia);
    return body;
  }
  for (const MassElement& e : elements) body.mass += e.mass;
  if (body.mass < kMinMass) {
    throw std::domain_error("body mass is too small to define a centre of mass");
  }
  for (const MassElement& e : elements)
    for (int k = 0; k < 3; ++k) body.com[k] += e.mass * e.pos[k];
  for (int k = 0; k < 3; ++k) body.com[k] /= body.mass;
  for (const MassElement& e : elements) {
    const Mat3d own = rotate_principal_inertia(e.quat, e.principal_inertia);
    const Vec3d d{e.pos[0] - body.com[0], e.pos[1] - body.com[1], e.pos[2] - body.com[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double parallel_axis = e.mass * ((i == j ? d2 : 0.0) - d[i] * d[j]);
        body.inertia[3 * i + j] += own[3 * i + j] + parallel_axis;
      }
  }
  return body;
}

}  // namespace mpyr::engine
