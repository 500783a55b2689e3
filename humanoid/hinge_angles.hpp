// The humanoid's 69 hinge angles from SMPL local joint rotations and back. Each body turns about
// its local x, then y, then z hinge (MuJoCo applies a body's joints in order), so a local
// rotation R = Rx(a) Ry(b) Rz(c) and its hinge angles are the x-y-z Tait-Bryan angles (a, b, c).
#pragma once

#include <span>
#include <vector>

#include "humanoid/hinge_layout.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

// Principal decomposition: b in [-pi/2, pi/2], a and c in (-pi, pi].
Vec3 hinge_angles_from_rotation(const Quat& local_rotation);
Quat rotation_from_hinge_angles(const Vec3& angles);

// The representative of `angles` (each shifted by a multiple of 2 pi) nearest to `previous`, so a
// track of angles stays continuous where a joint turns past +-pi (unwrapping).
Vec3 unwrap_angles(const Vec3& angles, const Vec3& previous);

// frames x 69 unwrapped hinge angles (rad) of frames x 23 local joint rotations (joints 1..23).
std::vector<double> hinge_angle_track(std::span<const Quat> joint_rotations, int frame_count);

}  // namespace mpyr::humanoid
