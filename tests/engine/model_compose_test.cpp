// Scenes composed from several MJCF files (engine/model_compose.hpp) against the same scene
// written as one file: the same model arrays and, stepped with contacts, the same states bit for
// bit; and the refusals (a taken name, a second floor, another timestep).
#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "engine/model_compose.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

const char* kWhole = R"(
<mujoco model="whole">
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <body name="arm" pos="0 0 1">
      <joint name="shoulder" type="hinge" axis="0 1 0"/>
      <geom name="arm" type="capsule" fromto="0 0 0 0.5 0 0" size="0.05" density="1000"/>
    </body>
    <body name="box" pos="0.4 0.1 0.3">
      <freejoint name="box"/>
      <geom name="box" type="box" size="0.1 0.1 0.1" density="300"/>
      <body name="lid" pos="0 0 0.12">
        <joint name="lid" type="hinge" axis="1 0 0"/>
        <geom name="lid" type="box" size="0.1 0.1 0.02" density="300"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="shoulder" joint="shoulder" gear="2"/>
    <motor name="lid" joint="lid" gear="1"/>
  </actuator>
</mujoco>)";

const char* kBase = R"(
<mujoco model="base">
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <body name="arm" pos="0 0 1">
      <joint name="shoulder" type="hinge" axis="0 1 0"/>
      <geom name="arm" type="capsule" fromto="0 0 0 0.5 0 0" size="0.05" density="1000"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="shoulder" joint="shoulder" gear="2"/>
  </actuator>
</mujoco>)";

const char* kObject = R"(
<mujoco model="object">
  <worldbody>
    <body name="box" pos="0.4 0.1 0.3">
      <freejoint name="box"/>
      <geom name="box" type="box" size="0.1 0.1 0.1" density="300"/>
      <body name="lid" pos="0 0 0.12">
        <joint name="lid" type="hinge" axis="1 0 0"/>
        <geom name="lid" type="box" size="0.1 0.1 0.02" density="300"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="lid" joint="lid" gear="1"/>
  </actuator>
</mujoco>)";

TEST(ModelCompose, EqualsTheSceneWrittenAsOneFile) {
  const Model whole = load_mjcf_string(kWhole, "whole.xml");
  const Model scene = compose(load_mjcf_string(kBase, "base.xml"), load_mjcf_string(kObject, "object.xml"));
  EXPECT_EQ(scene.source_path, "base.xml + object.xml");
  EXPECT_EQ(scene.body_name, whole.body_name);
  EXPECT_EQ(scene.body_parent, whole.body_parent);
  EXPECT_EQ(scene.body_mass, whole.body_mass);
  EXPECT_EQ(scene.joint_name, whole.joint_name);
  EXPECT_EQ(scene.joint_qpos_adr, whole.joint_qpos_adr);
  EXPECT_EQ(scene.dof_parent, whole.dof_parent);
  EXPECT_EQ(scene.geom_name, whole.geom_name);
  EXPECT_EQ(scene.geom_body, whole.geom_body);
  EXPECT_EQ(scene.actuator_joint, whole.actuator_joint);
  EXPECT_EQ(scene.qpos0, whole.qpos0);
  ASSERT_EQ(scene.nq, whole.nq);
  ASSERT_EQ(scene.nv, whole.nv);

  Simulator<float> a(whole, StepConfig{}), b(scene, StepConfig{});
  auto sa = a.make_state(5), sb = b.make_state(5);
  for (int e = 0; e < 5; ++e)
    for (int u = 0; u < 2; ++u) sa.u(u, e) = sb.u(u, e) = 0.3f * static_cast<float>(e - u);
  for (int n = 0; n < 240; ++n) {
    a.step(sa);
    b.step(sb);
  }
  EXPECT_EQ(batch_state_hash(sa), batch_state_hash(sb));
  EXPECT_GT(sa.contact_count[0], 0);  // the box came to rest on the floor: contacts were tested
}

TEST(ModelCompose, RefusesATakenNameASecondFloorAndAnotherTimestep) {
  const Model base = load_mjcf_string(kBase, "base.xml");
  try {
    compose(load_mjcf_string(kWhole, "base.xml"), load_mjcf_string(kObject, "again.xml"));
    FAIL() << "an object whose body is already in the base was not refused";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("base.xml + again.xml: the object's body 'box' is already"),
              std::string::npos)
        << error.what();
  }
  const Model floor = load_mjcf_string(R"(<mujoco><worldbody>
      <geom name="floor2" type="plane" size="1 1 0.1"/></worldbody></mujoco>)",
                                       "floor.xml");
  EXPECT_THROW(compose(base, floor), std::invalid_argument);
  const Model fast = load_mjcf_string(R"(<mujoco><option timestep="0.001"/><worldbody>
      <body name="ball"><freejoint/><geom type="sphere" size="0.1"/></body></worldbody></mujoco>)",
                                      "fast.xml");
  EXPECT_THROW(compose(base, fast), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::engine
