// SMPL skeleton extraction (by body name, so the Model's body order does not matter) and its
// forward kinematics, in SMPL joint order where every parent precedes its children.
#include "humanoid/smpl_skeleton.hpp"

#include <algorithm>
#include <stdexcept>

namespace mpyr::humanoid {

const std::array<const char*, kSmplJointCount> kSmplJointNames = {
    "Pelvis", "L_Hip",    "L_Knee",     "L_Ankle", "L_Toe",   "R_Hip",  "R_Knee",   "R_Ankle",
    "R_Toe",  "Torso",    "Spine",      "Chest",   "Neck",    "Head",   "L_Thorax", "L_Shoulder",
    "L_Elbow", "L_Wrist", "L_Hand",     "R_Thorax", "R_Shoulder", "R_Elbow", "R_Wrist", "R_Hand"};
const std::array<int, kSmplJointCount> kSmplParents = {-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10,
                                                       11, 12, 11, 14, 15, 16, 17, 11, 19, 20, 21, 22};

int smpl_joint_index(const std::string& name) {
  for (int j = 0; j < kSmplJointCount; ++j)
    if (name == kSmplJointNames[static_cast<std::size_t>(j)]) return j;
  return -1;
}

SmplSkeleton smpl_skeleton_from_model(const engine::Model& model) {
  SmplSkeleton skeleton;
  skeleton.source = model.source_path;
  std::array<int, kSmplJointCount> body{};
  for (int j = 0; j < kSmplJointCount; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    body[ju] = model.find_body(kSmplJointNames[ju]);
    if (body[ju] < 0)
      throw std::invalid_argument(model.source_path + ": expected an SMPL body '" + kSmplJointNames[ju] + "', found none");
    if (kSmplParents[ju] >= 0) {
      const int expected_parent = body[static_cast<std::size_t>(kSmplParents[ju])];
      const int parent = model.body_parent[static_cast<std::size_t>(body[ju])];
      if (parent != expected_parent)
        throw std::invalid_argument(model.source_path + ": expected body '" + kSmplJointNames[ju] + "' to be a child of '" +
                                    kSmplJointNames[static_cast<std::size_t>(kSmplParents[ju])] + "', found parent '" +
                                    (parent >= 0 ? model.body_name[static_cast<std::size_t>(parent)] : "none") + "'");
    } else if (model.body_parent[static_cast<std::size_t>(body[ju])] != 0) {
      throw std::invalid_argument(model.source_path + ": expected 'Pelvis' to be a child of the world body");
    }
    const auto b = static_cast<std::size_t>(body[ju]);
    skeleton.offset[ju] = model.body_pos[b];
    skeleton.rest_quat[ju] = quat_normalized(model.body_quat[b]);
  }
  for (const int foot : {3, 4, 7, 8}) {
    const auto b = static_cast<std::size_t>(body[static_cast<std::size_t>(foot)]);
    for (int g = model.body_geom_start[b]; g < model.body_geom_start[b] + model.body_geom_count[b]; ++g) {
      const auto gu = static_cast<std::size_t>(g);
      if (model.geom_type[gu] == engine::GeomType::Plane) continue;
      skeleton.foot_shapes.push_back({foot, model.geom_type[gu], model.geom_pos[gu], quat_normalized(model.geom_quat[gu]),
                                      model.geom_size[gu]});
    }
  }
  return skeleton;
}

SmplPose smpl_forward_kinematics(const SmplSkeleton& skeleton, const Vec3& root_position, const Quat& root_rotation,
                                 std::span<const Quat> joint_rotations) {
  if (joint_rotations.size() != kSmplJointCount - 1)
    throw std::invalid_argument("smpl_forward_kinematics: expected 23 joint rotations, found " +
                                std::to_string(joint_rotations.size()));
  SmplPose pose;
  pose.position[0] = root_position;
  pose.rotation[0] = quat_normalized(root_rotation);
  for (std::size_t j = 1; j < kSmplJointCount; ++j) {
    const auto parent = static_cast<std::size_t>(kSmplParents[j]);
    const Vec3 offset = quat_rotate(pose.rotation[parent], skeleton.offset[j]);
    for (int a = 0; a < 3; ++a) pose.position[j][a] = pose.position[parent][a] + offset[a];
    pose.rotation[j] =
        quat_normalized(quat_multiply(quat_multiply(pose.rotation[parent], skeleton.rest_quat[j]), joint_rotations[j - 1]));
  }
  return pose;
}

double lowest_foot_height(const SmplSkeleton& skeleton, const SmplPose& pose) {
  return std::min(lowest_foot_height(skeleton, pose, 0), lowest_foot_height(skeleton, pose, 1));
}

double lowest_foot_height(const SmplSkeleton& skeleton, const SmplPose& pose, int side) {
  const int ankle = side == 0 ? 3 : 7, toe = side == 0 ? 4 : 8;
  double lowest = 1e300;
  const auto world_z = [&](int joint, const Vec3& local) {
    const auto j = static_cast<std::size_t>(joint);
    return pose.position[j][2] + quat_rotate(pose.rotation[j], local)[2];
  };
  for (const FootShape& shape : skeleton.foot_shapes) {
    if (shape.joint != ankle && shape.joint != toe) continue;
    const auto rotate = [&](const Vec3& v) { return quat_rotate(shape.quat, v); };
    if (shape.type == engine::GeomType::Box) {
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 c = rotate({(corner & 1 ? 1 : -1) * shape.size[0], (corner & 2 ? 1 : -1) * shape.size[1],
                               (corner & 4 ? 1 : -1) * shape.size[2]});
        lowest = std::min(lowest, world_z(shape.joint, {shape.pos[0] + c[0], shape.pos[1] + c[1], shape.pos[2] + c[2]}));
      }
    } else {
      const double half = shape.type == engine::GeomType::Capsule ? shape.size[1] : 0.0;
      for (const double end : {-half, half}) {
        const Vec3 c = rotate({0.0, 0.0, end});
        lowest = std::min(lowest, world_z(shape.joint, {shape.pos[0] + c[0], shape.pos[1] + c[1], shape.pos[2] + c[2]}) -
                                      shape.size[0]);
      }
    }
  }
  if (skeleton.foot_shapes.empty())
    for (const int foot : {ankle, toe}) lowest = std::min(lowest, pose.position[static_cast<std::size_t>(foot)][2]);
  return lowest;
}

}  // namespace mpyr::humanoid
