// The 24-joint SMPL humanoid as a kinematic skeleton, taken from the engine Model of
// assets/smpl_humanoid.xml: parents, rest offsets and frames, foot shapes for grounding, and a
// double-precision forward kinematics over the 24 bodies.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/rotation.hpp"

namespace mpyr::humanoid {

constexpr int kSmplJointCount = 24;  // Pelvis (root) + 23 joints with three hinges each
extern const std::array<const char*, kSmplJointCount> kSmplJointNames;
extern const std::array<int, kSmplJointCount> kSmplParents;  // -1 for the Pelvis

int smpl_joint_index(const std::string& name);  // -1 when not an SMPL joint name

// A collision shape of a foot body, in that body's frame (for grounding).
struct FootShape {
  int joint = 0;  // SMPL index (L_Ankle, L_Toe, R_Ankle or R_Toe)
  engine::GeomType type = engine::GeomType::Box;
  Vec3 pos{};
  Quat quat = quat_identity();
  Vec3 size{};  // box half sizes; sphere (r); capsule (r, half length along local z)
};

struct SmplSkeleton {
  std::string source;                           // model file, for messages
  std::array<Vec3, kSmplJointCount> offset{};   // body origin in the parent body frame (m); Pelvis: rest world position
  std::array<Quat, kSmplJointCount> rest_quat{};  // body frame in the parent body frame; Pelvis: rest world orientation
  std::vector<FootShape> foot_shapes;
};

// Throws std::invalid_argument naming the model file and the body when a SMPL body is missing or
// has another parent.
SmplSkeleton smpl_skeleton_from_model(const engine::Model& model);

// World frames of the 24 bodies for a root pose and 23 local joint rotations (joints 1..23, each
// the rotation of the body frame relative to its rest frame in the parent).
struct SmplPose {
  std::array<Vec3, kSmplJointCount> position{};
  std::array<Quat, kSmplJointCount> rotation{};
};
SmplPose smpl_forward_kinematics(const SmplSkeleton& skeleton, const Vec3& root_position, const Quat& root_rotation,
                                 std::span<const Quat> joint_rotations);

// Lowest world height (z) of any foot shape in `pose`; the lowest foot body origin when the model
// has no foot shapes.
double lowest_foot_height(const SmplSkeleton& skeleton, const SmplPose& pose);
// The same over one foot: side 0 = left (L_Ankle, L_Toe), 1 = right (R_Ankle, R_Toe).
double lowest_foot_height(const SmplSkeleton& skeleton, const SmplPose& pose, int side);

}  // namespace mpyr::humanoid
