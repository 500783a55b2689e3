// General narrow phase through FCL 0.7 (with libccd), scalar double: every geom pair without an
// analytic kernel in collision_primitives.hpp (box-box, box-sphere, box-capsule, later convex
// props), with the same output conventions as those kernels. Also an oracle for tests.
#pragma once

#include <vector>

#include "engine/collision_primitives.hpp"
#include "engine/model.hpp"

namespace mpyr::engine {

// One geom placed in the world, sizes as in Model::geom_size: sphere (r), capsule (r, half length
// along local z), box (half sizes), plane (ignored: planes are infinite for collision, like
// MuJoCo's; the solid side is below local z).
struct GeomShape {
  GeomType type = GeomType::Sphere;
  Vec3d position_world{0.0, 0.0, 0.0};
  Mat3d rotation_world{1.0, 0.0, 0.0, 0.0, 1.0,
                       0.0, 0.0, 0.0, 1.0};  // row-major; columns = local axes
  Vec3d size{0.0, 0.0, 0.0};
};

// Radius of a sphere about the geom origin that contains the geom; +infinity for a plane. The
// broad phase calls collide_fcl only for pairs whose bounding spheres overlap.
double bounding_radius(GeomType type, const Vec3d& size);

// Contact candidates between a and b: distance < 0 when penetrating, normal from a to b, position
// midway between the surfaces (ContactCandidate's conventions). Penetrating pairs yield FCL's
// contacts (at most max_contacts; box-box gives up to 4 on a face contact); separated pairs yield
// one candidate at the closest points, so the contact stage can apply a margin; plane-plane and
// max_contacts <= 0 yield none. Accuracy per pair is measured in
// tests/engine/collision_fcl_test.cpp and stated in docs/collision.md.
std::vector<ContactCandidate<double>> collide_fcl(const GeomShape& a, const GeomShape& b,
                                                  int max_contacts);

}  // namespace mpyr::engine
