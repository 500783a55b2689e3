// Mass properties of geoms and bodies from geometry and density, following MuJoCo 2.2.2's
// compiler rules exactly (volume, inertia of sphere / capsule / box, `fromto` frames, and the
// parallel-axis sum of a body's geoms), so our Model matches an mjModel built from the same MJCF.
#pragma once

#include <array>
#include <vector>

#include "engine/model.hpp"

namespace mpyr::engine {

// Volume (m^3) of a solid geom. Sizes follow MJCF: sphere (radius), capsule (radius, half length
// of the cylinder part), box (half sizes). Planes have no volume.
double geom_volume(GeomType type, const Vec3d& size);

// Principal moments of inertia (kg m^2) about the geom centre, in the geom frame (capsule axis
// along local z), for a solid of the given mass.
Vec3d geom_principal_inertia(GeomType type, const Vec3d& size, double mass);

// Frame of a geom given by MJCF `fromto` (two points in the body frame).
struct FromtoFrame {
  Vec3d pos;           // midpoint of the segment
  Quatd quat;          // local z along the segment (see fromto_frame)
  double half_length;  // |segment| / 2
};
FromtoFrame fromto_frame(const std::array<double, 6>& fromto);

// MuJoCo's minimal rotation taking +z onto `direction` (need not be unit length). For direction
// parallel to -z the rotation is half a turn about +x.
Quatd quat_from_z_to(const Vec3d& direction);

// Rotation matrix (row-major) of a unit quaternion (w, x, y, z).
Mat3d quat_to_matrix(const Quatd& q);

// R diag(principal) R^T: a principal inertia expressed in the parent frame's axes.
Mat3d rotate_principal_inertia(const Quatd& frame_quat, const Vec3d& principal);

// One rigid piece of a body (a geom): mass, centre and principal inertia, in the body frame.
struct MassElement {
  double mass = 0.0;
  Vec3d pos{0, 0, 0};
  Quatd quat{1, 0, 0, 0};
  Vec3d principal_inertia{0, 0, 0};
};

struct BodyMassProperties {
  double mass = 0.0;   // kg
  Vec3d com{0, 0, 0};  // centre of mass in the body frame (m)
  Mat3d inertia{};     // about com, body-frame axes (kg m^2), row-major
};

// Sum of the elements: total mass, mass-weighted centre, and inertia about that centre by the
// parallel-axis theorem. As in MuJoCo, a single element keeps its own centre even when massless,
// and several elements whose total mass is below 1e-15 kg have no centre: std::domain_error.
BodyMassProperties combine_mass_elements(const std::vector<MassElement>& elements);

}  // namespace mpyr::engine
