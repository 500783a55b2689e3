// Model::finalize builds the dof tree and addresses from the joint list.
#include "engine/model.hpp"

#include <gtest/gtest.h>

namespace mpyr::engine {
namespace {

Model two_link_model() {
  Model m;
  m.source_path = "<test>";
  m.body_name = {"world", "root", "link"};
  m.body_parent = {-1, 0, 1};
  m.body_pos = {Vec3d{0, 0, 0}, Vec3d{0, 0, 1}, Vec3d{0, 0, -0.5}};
  m.body_quat = {Quatd{1, 0, 0, 0}, Quatd{1, 0, 0, 0}, Quatd{1, 0, 0, 0}};
  m.body_mass = {0, 1, 1};
  m.body_com = {Vec3d{}, Vec3d{}, Vec3d{}};
  m.body_inertia = {Mat3d{}, Mat3d{1, 0, 0, 0, 1, 0, 0, 0, 1}, Mat3d{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  m.joint_name = {"free", "hx", "hy"};
  m.joint_type = {JointType::Free, JointType::Hinge, JointType::Hinge};
  m.joint_body = {1, 2, 2};
  m.finalize();
  return m;
}

TEST(Model, DofTreeFollowsJointsAndBodies) {
  const Model m = two_link_model();
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 8);
  EXPECT_EQ(m.dof_parent[0], -1);
  EXPECT_EQ(m.dof_parent[5], 4);
  EXPECT_EQ(m.dof_parent[6], 5);  // first hinge hangs off the free joint's last dof
  EXPECT_EQ(m.dof_parent[7], 6);  // second hinge of the same body
  EXPECT_EQ(m.dof_depth[7], 8);
  EXPECT_EQ(m.joint_qpos_adr[1], 7);
  EXPECT_DOUBLE_EQ(m.qpos0[2], 1.0);  // free joint starts at the body pose
  EXPECT_DOUBLE_EQ(m.qpos0[3], 1.0);
}

TEST(Model, RejectsBodiesBeforeTheirParent) {
  Model m = two_link_model();
  m.body_parent[1] = 2;
  EXPECT_THROW(m.finalize(), std::runtime_error);
}

}  // namespace
}  // namespace mpyr::engine
