// MJCF loader against MuJoCo 2.2.2 as the reference: every model here is loaded both by our
// loader and by mj_loadXML and compared field by field (bodies, inertia, joints, geoms, excludes,
// actuators). Also the errors for what the loader rejects, and the bundled Z-up humanoid.
#include "engine/mjcf_loader.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "engine/mass_properties.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::engine {
namespace {

const std::string kHumanoidPath = std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml";
constexpr double kRelTol = 1e-10;

// ---- MuJoCo side ----------------------------------------------------------------------------

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

MjModelPtr mujoco_load_file(const std::string& path) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << "MuJoCo rejected " << path << ": " << error;
  return MjModelPtr(m);
}

// MuJoCo 2.2.2 reads XML only from files (or a VFS); a temporary file is simplest.
std::string write_temp_xml(const std::string& xml, const std::string& stem) {
  const std::string path = mpyr::testing::temp_path("mpyr_mjcf_loader_test", stem + ".xml");
  std::ofstream(path) << xml;
  return path;
}

MjModelPtr mujoco_load_string(const std::string& xml) {
  return mujoco_load_file(write_temp_xml(xml, "mujoco_reference"));
}

std::string mj_name(const mjModel* m, int type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

// ---- comparison -----------------------------------------------------------------------------

// Largest difference relative to the largest reference entry (absolute when the reference is 0).
template <class A, class B>
double relative_error(const A& ours, const B* reference, size_t n) {
  double diff = 0.0, scale = 0.0;
  for (size_t k = 0; k < n; ++k) {
    diff =
        std::max(diff, std::fabs(static_cast<double>(ours[k]) - static_cast<double>(reference[k])));
    scale = std::max(scale, std::fabs(static_cast<double>(reference[k])));
  }
  return scale > 0.0 ? diff / scale : diff;
}

struct ErrorSummary {
  double mass = 0, com = 0, inertia = 0, principal_inertia = 0, body_frame = 0, geom = 0, joint = 0;
};

int mujoco_geom_type(GeomType t) {
  switch (t) {
    case GeomType::Plane:
      return mjGEOM_PLANE;
    case GeomType::Sphere:
      return mjGEOM_SPHERE;
    case GeomType::Capsule:
      return mjGEOM_CAPSULE;
    case GeomType::Box:
      return mjGEOM_BOX;
  }
  return -1;
}

int mujoco_joint_type(JointType t) {
  switch (t) {
    case JointType::Free:
      return mjJNT_FREE;
    case JointType::Ball:
      return mjJNT_BALL;
    case JointType::Hinge:
      return mjJNT_HINGE;
  }
  return -1;
}

// Compares everything the loader fills against MuJoCo's compiled model.
ErrorSummary expect_matches_mujoco(const Model& ours, const mjModel* m,
                                   const std::set<int>& diagonalised_by_mujoco = {}) {
  ErrorSummary worst;
  auto track = [](double& slot, double error) {
    slot = std::max(slot, error);
    return error;
  };
  EXPECT_EQ(ours.nbody(), m->nbody);
  EXPECT_EQ(ours.njoint(), m->njnt);
  EXPECT_EQ(ours.nq, m->nq);
  EXPECT_EQ(ours.nv, m->nv);
  EXPECT_EQ(ours.ngeom(), m->ngeom);
  EXPECT_EQ(ours.nu(), m->nu);
  if (ours.nbody() != m->nbody || ours.njoint() != m->njnt || ours.ngeom() != m->ngeom ||
      ours.nu() != m->nu || ours.nq != m->nq || ours.nv != m->nv) {
    return worst;
  }
  // Without <option timestep> we keep the project's 1/120 s (docs/mjcf.md); MuJoCo's is 0.002.
  EXPECT_EQ(ours.timestep, m->opt.timestep == 0.002 ? 1.0 / 120.0 : m->opt.timestep);
  EXPECT_LT(relative_error(ours.gravity, m->opt.gravity, 3), 1e-15);

  for (int b = 0; b < m->nbody; ++b) {
    SCOPED_TRACE("body " + std::to_string(b) + " " + ours.body_name[b]);
    if (b > 0) {
      EXPECT_EQ(ours.body_name[b], mj_name(m, mjOBJ_BODY, b));
    }
    EXPECT_EQ(ours.body_parent[b], b == 0 ? -1 : m->body_parentid[b]);
    EXPECT_LT(track(worst.body_frame, relative_error(ours.body_pos[b], m->body_pos + 3 * b, 3)),
              kRelTol);
    EXPECT_LT(track(worst.body_frame, relative_error(ours.body_quat[b], m->body_quat + 4 * b, 4)),
              kRelTol);
    EXPECT_LT(track(worst.mass, relative_error(&ours.body_mass[b], m->body_mass + b, 1)), kRelTol);
    EXPECT_LT(track(worst.com, relative_error(ours.body_com[b], m->body_ipos + 3 * b, 3)), kRelTol);
    // MuJoCo keeps principal moments and their frame; rebuild the full body-frame inertia.
    mjtNum rotation[9];
    mju_quat2Mat(rotation, m->body_iquat + 4 * b);
    double full[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        full[3 * i + j] = 0.0;
        for (int k = 0; k < 3; ++k)
          full[3 * i + j] += rotation[3 * i + k] * m->body_inertia[3 * b + k] * rotation[3 * j + k];
      }
    // Where MuJoCo had to diagonalise a full matrix (several geoms, or fullinertia), its
    // iterative eigen-solver leaves its principal axes, hence the rebuilt matrix, good to about
    // 1e-7 only; its eigenvalues stay exact to rounding, and those are held to kRelTol.
    const bool diagonalised = ours.body_geom_count[b] > 1 || diagonalised_by_mujoco.count(b);
    const double full_error = relative_error(ours.body_inertia[b], full, 9);
    if (diagonalised) {
      EXPECT_LT(full_error, 1e-6);
    } else {
      EXPECT_LT(track(worst.inertia, full_error), kRelTol);
    }
    std::array<double, 3> reference_principal{m->body_inertia[3 * b], m->body_inertia[3 * b + 1],
                                              m->body_inertia[3 * b + 2]};
    std::sort(reference_principal.rbegin(), reference_principal.rend());
    EXPECT_LT(track(worst.principal_inertia,
                    relative_error(ours.body_principal_inertia[b], reference_principal.data(), 3)),
              kRelTol);
  }

  for (int j = 0; j < m->njnt; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j) + " " + ours.joint_name[j]);
    EXPECT_EQ(ours.joint_name[j], mj_name(m, mjOBJ_JOINT, j));
    EXPECT_EQ(mujoco_joint_type(ours.joint_type[j]), m->jnt_type[j]);
    EXPECT_EQ(ours.joint_body[j], m->jnt_bodyid[j]);
    EXPECT_EQ(ours.joint_qpos_adr[j], m->jnt_qposadr[j]);
    EXPECT_EQ(ours.joint_dof_adr[j], m->jnt_dofadr[j]);
    EXPECT_LT(track(worst.joint, relative_error(ours.joint_pos[j], m->jnt_pos + 3 * j, 3)),
              kRelTol);
    EXPECT_LT(track(worst.joint, relative_error(ours.joint_axis[j], m->jnt_axis + 3 * j, 3)),
              kRelTol);
    EXPECT_EQ(ours.joint_limited[j], m->jnt_limited[j] != 0);
    EXPECT_LT(track(worst.joint, relative_error(ours.joint_range[j], m->jnt_range + 2 * j, 2)),
              kRelTol);
    EXPECT_EQ(ours.joint_stiffness[j], m->jnt_stiffness[j]);
    const auto& user = ours.joint_user[j];
    EXPECT_LE(static_cast<int>(user.size()), m->nuser_jnt);
    if (static_cast<int>(user.size()) > m->nuser_jnt) continue;
    for (int k = 0; k < m->nuser_jnt; ++k) {
      EXPECT_EQ(k < static_cast<int>(user.size()) ? user[k] : 0.0,
                m->jnt_user[m->nuser_jnt * j + k]);
    }
    const auto user_or_zero = [&](size_t k) {
      return k < user.size() ? m->jnt_user[m->nuser_jnt * j + k] : 0.0;
    };
    EXPECT_EQ(ours.joint_kp[j], user_or_zero(0));
    EXPECT_EQ(ours.joint_kd[j], user_or_zero(1));
    EXPECT_EQ(ours.joint_torque_limit[j], user_or_zero(3));
  }
  for (int d = 0; d < m->nv; ++d) {
    EXPECT_EQ(ours.dof_armature[d], m->dof_armature[d]) << "dof " << d;
    EXPECT_EQ(ours.dof_damping[d], m->dof_damping[d]) << "dof " << d;
    EXPECT_EQ(ours.dof_body[d], m->dof_bodyid[d]) << "dof " << d;
    EXPECT_EQ(ours.dof_parent[d], m->dof_parentid[d]) << "dof " << d;
  }
  EXPECT_LT(track(worst.joint, relative_error(ours.qpos0, m->qpos0, m->nq)), kRelTol);

  for (int g = 0; g < m->ngeom; ++g) {
    SCOPED_TRACE("geom " + std::to_string(g) + " " + ours.geom_name[g]);
    EXPECT_EQ(ours.geom_name[g], mj_name(m, mjOBJ_GEOM, g));
    EXPECT_EQ(mujoco_geom_type(ours.geom_type[g]), m->geom_type[g]);
    EXPECT_EQ(ours.geom_body[g], m->geom_bodyid[g]);
    EXPECT_LT(track(worst.geom, relative_error(ours.geom_size[g], m->geom_size + 3 * g, 3)),
              kRelTol);
    EXPECT_LT(track(worst.geom, relative_error(ours.geom_pos[g], m->geom_pos + 3 * g, 3)), kRelTol);
    EXPECT_LT(track(worst.geom, relative_error(ours.geom_quat[g], m->geom_quat + 4 * g, 4)),
              kRelTol);
    EXPECT_LT(relative_error(ours.geom_friction[g], m->geom_friction + 3 * g, 3), kRelTol);
    EXPECT_EQ(ours.geom_contype[g], m->geom_contype[g]);
    EXPECT_EQ(ours.geom_conaffinity[g], m->geom_conaffinity[g]);
    EXPECT_EQ(ours.geom_condim[g], m->geom_condim[g]);
    EXPECT_EQ(ours.geom_margin[g], m->geom_margin[g]);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(ours.geom_rgba[g][k], m->geom_rgba[4 * g + k]);
  }

  EXPECT_EQ(static_cast<int>(ours.contact_exclude.size()), m->nexclude);
  for (int e = 0; e < m->nexclude; ++e) {
    const int body1 = (m->exclude_signature[e] >> 16) - 1;
    const int body2 = (m->exclude_signature[e] & 0xFFFF) - 1;
    EXPECT_TRUE(ours.is_excluded(body1, body2)) << "exclude " << e;
  }

  for (int a = 0; a < m->nu; ++a) {
    SCOPED_TRACE("actuator " + std::to_string(a) + " " + ours.actuator_name[a]);
    EXPECT_EQ(ours.actuator_name[a], mj_name(m, mjOBJ_ACTUATOR, a));
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(ours.actuator_joint[a], m->actuator_trnid[2 * a]);
    EXPECT_EQ(ours.actuator_gear[a], m->actuator_gear[6 * a]);
  }
  return worst;
}

// Loads the same text with both loaders and compares.
ErrorSummary expect_same_as_mujoco(const std::string& xml,
                                   const std::set<int>& diagonalised_by_mujoco = {}) {
  const Model ours = load_mjcf_string(xml, "inline.xml");
  const MjModelPtr reference = mujoco_load_string(xml);
  if (!reference) return {};
  const ErrorSummary worst = expect_matches_mujoco(ours, reference.get(), diagonalised_by_mujoco);
  std::cout << "inline model vs MuJoCo, max relative error: mass " << worst.mass << ", com "
            << worst.com << ", principal inertia " << worst.principal_inertia << ", geoms "
            << worst.geom << "\n";
  return worst;
}

// ---- forward kinematics at qpos0, only what the tests need ----------------------------------

Quatd quat_mul(const Quatd& a, const Quatd& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Vec3d rotate(const Quatd& q, const Vec3d& v) {
  const Mat3d r = quat_to_matrix(q);
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

struct Pose {
  Vec3d pos;
  Quatd quat;
};

// World poses of all geoms with every joint at its reference (hinges 0, free = body pose).
std::vector<Pose> geom_world_poses(const Model& m) {
  std::vector<Pose> body(m.nbody(), Pose{{0, 0, 0}, {1, 0, 0, 0}});
  for (int b = 1; b < m.nbody(); ++b) {
    const Pose& parent = body[m.body_parent[b]];
    const Vec3d offset = rotate(parent.quat, m.body_pos[b]);
    body[b] = {{parent.pos[0] + offset[0], parent.pos[1] + offset[1], parent.pos[2] + offset[2]},
               quat_mul(parent.quat, m.body_quat[b])};
  }
  std::vector<Pose> geoms;
  for (int g = 0; g < m.ngeom(); ++g) {
    const Pose& owner = body[m.geom_body[g]];
    const Vec3d offset = rotate(owner.quat, m.geom_pos[g]);
    geoms.push_back({{owner.pos[0] + offset[0], owner.pos[1] + offset[1], owner.pos[2] + offset[2]},
                     quat_mul(owner.quat, m.geom_quat[g])});
  }
  return geoms;
}

// Lowest world z of a geom (not defined for planes).
double lowest_point(const Model& m, int g, const Pose& pose) {
  const Mat3d r = quat_to_matrix(pose.quat);
  const Vec3d& s = m.geom_size[g];
  switch (m.geom_type[g]) {
    case GeomType::Sphere:
      return pose.pos[2] - s[0];
    case GeomType::Capsule:
      return pose.pos[2] - std::fabs(r[8]) * s[1] - s[0];
    case GeomType::Box:
      return pose.pos[2] - std::fabs(r[6]) * s[0] - std::fabs(r[7]) * s[1] - std::fabs(r[8]) * s[2];
    case GeomType::Plane:
      break;
  }
  return 0.0;
}

// ---- the bundled humanoid -------------------------------------------------------------------

TEST(MjcfLoader, HumanoidMatchesMuJoCo) {
  const Model ours = load_mjcf(kHumanoidPath);
  const MjModelPtr reference = mujoco_load_file(kHumanoidPath);
  ASSERT_TRUE(reference);
  const ErrorSummary worst = expect_matches_mujoco(ours, reference.get());
  std::cout << "max relative error vs MuJoCo: mass " << worst.mass << ", com " << worst.com
            << ", full inertia " << worst.inertia << ", principal inertia "
            << worst.principal_inertia << ", body frames " << worst.body_frame << ", geoms "
            << worst.geom << ", joints " << worst.joint << "\n";
  EXPECT_EQ(ours.nbody(), 25);
  EXPECT_EQ(ours.njoint(), 70);
  EXPECT_EQ(ours.nq, 76);
  EXPECT_EQ(ours.nv, 75);
  EXPECT_EQ(ours.nu(), 69);
  EXPECT_EQ(ours.contact_exclude.size(), 10u);
  // PHC's convention: kp, kd and torque limit come from user[0], user[1], user[3].
  const int knee = ours.find_joint("L_Knee_x");
  ASSERT_GE(knee, 0);
  EXPECT_EQ(ours.joint_kp[knee], 250.0);
  EXPECT_EQ(ours.joint_kd[knee], 2.5);
  EXPECT_EQ(ours.joint_torque_limit[knee], 500.0);
  // <freejoint> takes no defaults: no armature, although the default joint class sets 0.01.
  EXPECT_EQ(ours.dof_armature[0], 0.0);
  EXPECT_EQ(ours.dof_armature[6], 0.01);
}

TEST(MjcfLoader, HumanoidIsZUpAndStandsOnTheFloor) {
  const Model ours = load_mjcf(kHumanoidPath);
  const std::vector<Pose> poses = geom_world_poses(ours);
  double lowest = 1e9;
  for (int g = 0; g < ours.ngeom(); ++g) {
    if (ours.geom_type[g] != GeomType::Plane)
      lowest = std::min(lowest, lowest_point(ours, g, poses[g]));
  }
  EXPECT_NEAR(lowest, 0.0, 1e-12);
  const int head = ours.find_body("Head");
  const int toe = ours.find_body("L_Toe");
  int head_geom = ours.body_geom_start[head];
  EXPECT_GT(poses[head_geom].pos[2], 1.4);  // the head is up: the legs point along -z
  EXPECT_LT(poses[ours.body_geom_start[toe]].pos[2], 0.1);

  // Same numbers from MuJoCo's own kinematics.
  const MjModelPtr reference = mujoco_load_file(kHumanoidPath);
  ASSERT_TRUE(reference);
  mjData* data = mj_makeData(reference.get());
  mj_forward(reference.get(), data);
  for (int g = 0; g < ours.ngeom(); ++g) {
    EXPECT_LT(relative_error(poses[g].pos, data->geom_xpos + 3 * g, 3), 1e-12) << "geom " << g;
  }
  mj_deleteData(data);
}

// ---- Y-up vs Z-up: rotating the root is the only change needed ------------------------------

std::string chain_xml(const std::string& root_frame) {
  return R"(<mujoco>
  <worldbody>
    <geom type="plane" size="5 5 0.1"/>
    <body name="root" )" +
         root_frame + R"(>
      <freejoint/>
      <geom type="sphere" size="0.1"/>
      <body name="thigh" pos="0.1 -0.1 0.02">
        <joint type="hinge" axis="1 0 0" range="-90 90" limited="true"/>
        <geom type="capsule" size="0.05" fromto="0 0 0 0.01 -0.4 0.02"/>
        <body name="foot" pos="0.01 -0.45 0.02">
          <joint type="ball"/>
          <geom type="box" size="0.04 0.03 0.1" pos="0 -0.02 0.05"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";
}

TEST(MjcfLoader, YUpAndZUpDifferOnlyByTheRootRotation) {
  const std::string y_up = chain_xml(R"(pos="0.3 0.7 -0.2")");
  // +90 deg about x takes y to z: the Y-up root position (0.3, 0.7, -0.2) becomes (0.3, 0.2, 0.7).
  const std::string z_up =
      chain_xml(R"(pos="0.3 0.2 0.7" quat="0.7071067811865476 0.7071067811865476 0 0")");
  expect_same_as_mujoco(y_up);
  expect_same_as_mujoco(z_up);
  const Model a = load_mjcf_string(y_up, "y_up.xml");
  const Model b = load_mjcf_string(z_up, "z_up.xml");
  const std::vector<Pose> pa = geom_world_poses(a), pb = geom_world_poses(b);
  const Quatd to_z_up{std::sqrt(0.5), std::sqrt(0.5), 0, 0};
  for (int g = 1; g < a.ngeom(); ++g) {
    const Vec3d expected = rotate(to_z_up, pa[g].pos);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(pb[g].pos[k], expected[k], 1e-12) << "geom " << g;
    const Quatd expected_quat = quat_mul(to_z_up, pa[g].quat);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(pb[g].quat[k], expected_quat[k], 1e-12) << "geom " << g;
  }
  // In the Z-up model the chain hangs along -z: the foot box is the lowest geom.
  EXPECT_LT(pb[3].pos[2], pb[1].pos[2] - 0.5);
  // Body-frame quantities do not depend on where the root points.
  for (int body = 0; body < a.nbody(); ++body) {
    EXPECT_EQ(a.body_mass[body], b.body_mass[body]);
    EXPECT_EQ(a.body_inertia[body], b.body_inertia[body]);
  }
}

// ---- small models: defaults, classes, orientations, units, inertial --------------------------

TEST(MjcfLoader, DefaultsNestedClassesAndChildclass) {
  const std::string xml = R"(<mujoco model="classes">
  <default>
    <joint armature="0.1" damping="1" limited="true"/>
    <geom density="500" friction="0.7" rgba="1 0 0 1"/>
    <motor gear="2"/>
    <default class="limb">
      <joint damping="3" range="-30 30" user="100 10 0 80"/>
      <geom type="capsule" size="0.05" condim="1" margin="0.01"/>
      <default class="foot">
        <geom type="box" size="0.1 0.05 0.02" contype="2" conaffinity="4"/>
        <motor gear="5"/>
      </default>
    </default>
  </default>
  <worldbody>
    <geom type="plane" size="10 10 0.1"/>
    <body name="torso" pos="0 0 1">
      <freejoint name="root"/>
      <geom size="0.2"/>
      <body name="leg" childclass="limb" pos="0 0 -0.2">
        <joint name="hip" axis="1 0 0"/>
        <geom fromto="0 0 0 0 0 -0.4"/>
        <geom class="main" type="sphere" size="0.06" pos="0 0 -0.4"/>
        <body name="foot" pos="0 0 -0.45">
          <joint name="ankle" class="foot" axis="0 1 1" range="-10 20"/>
          <geom class="foot" pos="0.05 0 0" friction="0.9"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_motor" joint="hip"/>
    <motor name="ankle_motor" class="foot" joint="ankle"/>
  </actuator>
</mujoco>)";
  expect_same_as_mujoco(xml);
  const Model m = load_mjcf_string(xml, "classes.xml");
  EXPECT_EQ(m.name, "classes");
  const int hip = m.find_joint("hip"), ankle = m.find_joint("ankle");
  EXPECT_EQ(m.dof_damping[m.joint_dof_adr[hip]], 3.0);    // from class limb, via childclass
  EXPECT_EQ(m.dof_armature[m.joint_dof_adr[hip]], 0.1);   // inherited from main
  EXPECT_EQ(m.dof_damping[m.joint_dof_adr[ankle]], 3.0);  // foot inherits limb
  EXPECT_EQ(m.joint_kp[hip], 100.0);
  EXPECT_EQ(m.joint_torque_limit[hip], 80.0);
  EXPECT_EQ(m.geom_type[2], GeomType::Capsule);  // limb geom type
  EXPECT_EQ(m.geom_type[3], GeomType::Sphere);   // class="main" overrides childclass
  EXPECT_EQ(m.geom_contype[4], 2);
  EXPECT_EQ(m.geom_friction[4][0], 0.9);
  EXPECT_EQ(m.geom_friction[4][1], 0.005);  // MuJoCo's default torsional friction
  EXPECT_EQ(m.actuator_gear[0], 2.0);
  EXPECT_EQ(m.actuator_gear[1], 5.0);
}

TEST(MjcfLoader, FromtoCapsuleOrientationMatchesMuJoCo) {
  const char* segments[] = {"0 0 0 0 0 -1", "0 0 0 0 0 1",     "0.1 0.2 0.3 0.4 -0.5 0.6",
                            "0 0 0 1 0 0",  "0 0 0 0 1e-12 1", "-0.2 0.1 0 0.3 0.1 -0.4"};
  std::string xml = "<mujoco><worldbody><body>\n";
  for (const char* s : segments) {
    xml += std::string("<geom type=\"capsule\" size=\"0.05\" fromto=\"") + s + "\"/>\n";
  }
  xml += "<geom type=\"box\" size=\"0.05\" fromto=\"0 0 0 0.3 0.4 0\"/>\n";
  xml += "</body></worldbody></mujoco>";
  expect_same_as_mujoco(xml);
  const Model m = load_mjcf_string(xml, "fromto.xml");
  // Geometric meaning, independent of MuJoCo: local z lies along the segment.
  for (int g = 0; g < 6; ++g) {
    const Vec3d from{m.geom_pos[g][0], m.geom_pos[g][1], m.geom_pos[g][2]};
    const Vec3d z = rotate(m.geom_quat[g], {0, 0, 1});
    double segment[6];
    std::sscanf(segments[g], "%lf %lf %lf %lf %lf %lf", &segment[0], &segment[1], &segment[2],
                &segment[3], &segment[4], &segment[5]);
    const Vec3d d{segment[0] - segment[3], segment[1] - segment[4], segment[2] - segment[5]};
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    EXPECT_NEAR(m.geom_size[g][1], length / 2, 1e-15);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(from[k], 0.5 * (segment[k] + segment[k + 3]), 1e-15);
      EXPECT_NEAR(z[k], d[k] / length, 1e-9) << "geom " << g;
    }
  }
}

TEST(MjcfLoader, RadianAnglesEulerAndAxisAngle) {
  const std::string xml = R"(<mujoco>
  <compiler angle="radian" eulerseq="zyX"/>
  <worldbody>
    <body euler="0.3 -0.2 1.1">
      <joint type="hinge" range="-1.5 0.5" limited="true"/>
      <geom type="box" size="0.1 0.2 0.3" axisangle="1 2 3 0.7"/>
      <body axisangle="0 1 1 -2">
        <joint type="ball" range="0 1.2" limited="true"/>
        <geom type="capsule" size="0.05 0.2" euler="1 0.5 0.25"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";
  expect_same_as_mujoco(xml);
  const Model m = load_mjcf_string(xml, "radian.xml");
  EXPECT_EQ(m.joint_range[0][0], -1.5);  // radians are taken as they are
  EXPECT_EQ(m.joint_range[1][1], 1.2);

  const std::string degrees = R"(<mujoco>
  <worldbody>
    <body euler="30 -20 110">
      <joint type="hinge" range="-90 45" limited="true"/>
      <geom type="box" size="0.1 0.2 0.3" axisangle="1 2 3 70"/>
    </body>
  </worldbody>
</mujoco>)";
  expect_same_as_mujoco(degrees);
  const Model d = load_mjcf_string(degrees, "degrees.xml");
  EXPECT_NEAR(d.joint_range[0][1], M_PI / 4, 1e-15);
}

TEST(MjcfLoader, InertialElementAndInertiaFromGeom) {
  const std::string body_with_inertial = R"(
    <body pos="0 0 1">
      <joint type="hinge" axis="0 1 0"/>
      <inertial pos="0.1 0.2 0.3" mass="2.5" diaginertia="0.3 0.2 0.1" quat="0.9 0.1 0.3 -0.2"/>
      <geom type="sphere" size="0.1" pos="1 0 0"/>
    </body>
    <body pos="0 1 1">
      <joint type="hinge" axis="1 0 0"/>
      <inertial pos="0 0 -0.1" mass="1.5" fullinertia="0.3 0.25 0.2 0.01 -0.02 0.03"/>
      <geom type="box" size="0.1 0.2 0.3"/>
    </body>
    <body pos="1 1 1">
      <joint type="hinge" axis="1 0 0"/>
      <geom type="box" size="0.1 0.2 0.3" pos="0.1 0 0" mass="3"/>
      <geom type="capsule" size="0.1 0.2" pos="0 0.3 0" euler="10 20 30"/>
    </body>)";
  for (const char* mode : {"auto", "true"}) {
    SCOPED_TRACE(mode);
    const std::string xml = std::string("<mujoco><compiler inertiafromgeom=\"") + mode +
                            "\"/><worldbody>" + body_with_inertial + "</worldbody></mujoco>";
    // Body 2's fullinertia is diagonalised by MuJoCo when the inertial is used.
    expect_same_as_mujoco(xml, std::string(mode) == "auto" ? std::set<int>{2} : std::set<int>{});
  }
  const Model m = load_mjcf_string(
      "<mujoco><worldbody>" + body_with_inertial + "</worldbody></mujoco>", "inertial.xml");
  EXPECT_EQ(m.body_mass[1], 2.5);
  EXPECT_EQ(m.body_inertia[2][1], 0.01);  // fullinertia's Ixy lands off the diagonal
  const double capsule_mass = 1000.0 * M_PI * (0.01 * 0.4 + 4.0 * 0.001 / 3.0);  // r 0.1, h 0.4
  EXPECT_NEAR(m.body_mass[3], 3.0 + capsule_mass, 1e-12);
}

TEST(MjcfLoader, SectionsInAnyOrderAndIgnoredVisuals) {
  const std::string xml = R"(<mujoco>
  <actuator><motor joint="j" gear="3"/></actuator>
  <worldbody>
    <light pos="0 0 3"/>
    <camera pos="0 -3 1"/>
    <body name="b">
      <camera pos="0 0 1"/>
      <joint name="j" type="hinge" range="-20 20"/>
      <geom type="sphere" size="0.1" material="m" rgba="0.1 0.2 0.3 0.4"/>
    </body>
  </worldbody>
  <compiler autolimits="true"/>
  <option timestep="0.005" gravity="0 0 -1"/>
  <asset><texture name="t" builtin="flat" width="1" height="1"/><material name="m" texture="t"/></asset>
  <visual><headlight ambient="0.3 0.3 0.3"/></visual>
  <sensor/>
  <size njmax="10" nconmax="5"/>
</mujoco>)";
  expect_same_as_mujoco(xml);
  const Model m = load_mjcf_string(xml, "order.xml");
  EXPECT_TRUE(m.joint_limited[0]);  // autolimits applies although <compiler> comes after
  EXPECT_EQ(m.timestep, 0.005);
}

TEST(MjcfLoader, JointsAndGeomsAreNumberedPerBodyBeforeChildren) {
  // A child body written before its parent's own joint and geom: MuJoCo still numbers the
  // parent's first.
  const std::string xml = R"(<mujoco><worldbody>
    <body name="a">
      <body name="b"><joint name="jb"/><geom name="gb" size="0.1"/></body>
      <joint name="ja" axis="1 0 0"/>
      <geom name="ga" size="0.2"/>
    </body>
    <body name="c"><joint name="jc"/><geom name="gc" size="0.1"/></body>
  </worldbody></mujoco>)";
  expect_same_as_mujoco(xml);
  const Model m = load_mjcf_string(xml, "order.xml");
  EXPECT_EQ(m.joint_name, (std::vector<std::string>{"ja", "jb", "jc"}));
  EXPECT_EQ(m.geom_name, (std::vector<std::string>{"ga", "gb", "gc"}));
}

TEST(MjcfLoader, MasslessMovingBodyCarriedByAWeldedChild) {
  // MuJoCo accepts a jointed body without geoms when a child without joints has mass.
  const std::string xml = R"(<mujoco><worldbody>
    <body name="carrier"><joint axis="0 1 0"/>
      <body name="load" pos="0 0 -1"><geom type="box" size="0.1 0.1 0.1"/></body>
    </body>
  </worldbody></mujoco>)";
  expect_same_as_mujoco(xml);
}

// ---- errors ---------------------------------------------------------------------------------

// The message must name the file, the line, and every given fragment (element, attribute, value).
void expect_error(const std::string& xml, int line, std::initializer_list<std::string> fragments) {
  try {
    load_mjcf_string(xml, "broken_model.xml");
    ADD_FAILURE() << "no error for:\n" << xml;
  } catch (const MjcfError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("broken_model.xml:" + std::to_string(line) + ":"), std::string::npos)
        << message;
    EXPECT_EQ(error.line, line);
    for (const std::string& f : fragments)
      EXPECT_NE(message.find(f), std::string::npos) << f << " in: " << message;
  }
}

// A body whose third line holds the element under test.
std::string in_body(const std::string& line3) {
  return "<mujoco>\n<worldbody>\n<body name=\"b\">" + line3 +
         "<geom size=\"0.1\"/>\n</body>\n</worldbody>\n</mujoco>";
}

TEST(MjcfLoaderErrors, UnknownElement) {
  expect_error(in_body("<site name=\"s\"/>"), 3, {"<site", "unsupported element"});
  expect_error("<mujoco>\n<tendon/>\n</mujoco>", 2, {"<tendon>"});
}

TEST(MjcfLoaderErrors, UnknownAttribute) {
  expect_error(in_body("<geom size=\"0.1\" solref=\"0.02 1\"/>"), 3, {"<geom>", "'solref'"});
}

TEST(MjcfLoaderErrors, BadNumber) {
  expect_error(in_body("<geom type=\"box\" size=\"1 2 x\"/>"), 3,
               {"<geom>", "'size'", "'x'", "1 2 x"});
}

TEST(MjcfLoaderErrors, WrongVectorLength) {
  expect_error(in_body("<geom size=\"0.1\" pos=\"1 2\"/>"), 3, {"<geom>", "'pos'", "expected 3"});
  expect_error(in_body("<joint range=\"1 2 3\" limited=\"true\"/>"), 3, {"<joint>", "'range'"});
}

TEST(MjcfLoaderErrors, SlideJointIsUnsupported) {
  expect_error(in_body("<joint name=\"s\" type=\"slide\"/>"), 3,
               {"<joint name=\"s\">", "'type'", "slide"});
}

TEST(MjcfLoaderErrors, MissingFile) {
  const std::string path = ::testing::TempDir() + "/mpyr_no_such_model.xml";
  try {
    load_mjcf(path);
    ADD_FAILURE() << "no error";
  } catch (const MjcfError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("cannot open"), std::string::npos) << error.what();
  }
}

TEST(MjcfLoaderErrors, MalformedXml) {
  // tinyxml2 reports the element left open.
  expect_error("<mujoco>\n<worldbody>\n<body>\n</worldbody>\n</mujoco>", 3,
               {"malformed XML", "body"});
}

TEST(MjcfLoaderErrors, MeshGeomIsUnsupported) {
  expect_error(in_body("<geom type=\"mesh\"/>"), 3, {"<geom>", "'type'", "mesh"});
  expect_error("<mujoco>\n<asset>\n<mesh file=\"a.stl\"/>\n</asset>\n</mujoco>", 3, {"<mesh>"});
}

TEST(MjcfLoaderErrors, FreejointOnNonRootBody) {
  expect_error(
      "<mujoco>\n<worldbody>\n<body><geom size=\"1\"/>\n<body><freejoint name=\"f\"/>"
      "<geom size=\"1\"/></body>\n</body>\n</worldbody>\n</mujoco>",
      4, {"<freejoint name=\"f\">", "free joint"});
}

TEST(MjcfLoaderErrors, ExcludeNamingAnUnknownBody) {
  expect_error(
      "<mujoco>\n<worldbody>\n<body name=\"a\"><geom size=\"1\"/></body>\n</worldbody>\n"
      "<contact>\n<exclude body1=\"a\" body2=\"nope\"/>\n</contact>\n</mujoco>",
      6, {"<exclude>", "'body2'", "nope"});
}

TEST(MjcfLoaderErrors, RulesMuJoCoAlsoEnforces) {
  expect_error(in_body("<joint range=\"-10 10\"/>"), 3, {"<joint>", "limited"});
  expect_error(in_body("<joint range=\"10 -10\" limited=\"true\"/>"), 3, {"<joint>", "range"});
  expect_error(in_body("<geom size=\"0.1\" condim=\"2\"/>"), 3, {"'condim'"});
  expect_error(in_body("<geom type=\"sphere\" size=\"0.1\" fromto=\"0 0 0 1 1 1\"/>"), 3,
               {"fromto"});
  expect_error(in_body("<geom type=\"capsule\" size=\"0.1\"/>"), 3, {"capsule"});
  expect_error(in_body("<geom size=\"0.1\" quat=\"1 0 0 0\" euler=\"0 0 1\"/>"), 3, {"euler"});
  expect_error(in_body("<joint class=\"nope\"/>"), 3, {"'class'", "nope"});
  expect_error("<mujoco>\n<compiler coordinate=\"global\"/>\n</mujoco>", 2,
               {"<compiler>", "'coordinate'", "global"});
  expect_error("<mujoco>\n<sensor>\n<accelerometer site=\"s\"/>\n</sensor>\n</mujoco>", 3,
               {"<accelerometer"});
  expect_error(
      "<mujoco>\n<worldbody>\n<body name=\"m\">\n<joint/>\n</body>\n</worldbody>\n</mujoco>", 3,
      {"<body name=\"m\">", "mass"});
  expect_error(
      "<mujoco>\n<worldbody>\n<body name=\"x\"><geom size=\"1\"/></body>\n"
      "<body name=\"x\"><geom size=\"1\"/></body>\n</worldbody>\n</mujoco>",
      4, {"duplicate body name", "line 3"});
  expect_error("<mujoco>\n<actuator>\n<motor joint=\"nope\"/>\n</actuator>\n</mujoco>", 3,
               {"<motor>", "nope"});
}

TEST(MjcfLoaderErrors, DefaultsAndClasses) {
  expect_error(
      "<mujoco>\n<default>\n<geom size=\"1\"/>\n<geom density=\"2\"/>\n</default>\n</mujoco>", 4,
      {"<geom>", "only one"});
  expect_error("<mujoco>\n<default>\n<default>\n</default>\n</default>\n</mujoco>", 3,
               {"<default>", "class"});
  expect_error("<mujoco>\n<default>\n<joint name=\"j\"/>\n</default>\n</mujoco>", 3,
               {"<joint", "'name'"});
  expect_error(
      "<mujoco>\n<worldbody>\n<body childclass=\"nope\">\n</body>\n</worldbody>\n</mujoco>", 3,
      {"'childclass'", "nope"});
  expect_error("<mujoco>\n<default>\n<site/>\n</default>\n</mujoco>", 3, {"<site>"});
}

// Found by the parser fuzzer (tests/fuzz): a second <worldbody> put world geoms after the first
// one's bodies, which the model then refused with an error that was not an MjcfError.
TEST(MjcfLoaderErrors, OneWorldbodyOnly) {
  expect_error(
      "<mujoco>\n<worldbody>\n<body><geom size=\"1\"/></body>\n</worldbody>\n<worldbody>\n"
      "<geom type=\"plane\" size=\"1 1 1\"/>\n</worldbody>\n</mujoco>",
      5, {"<worldbody>", "only one <worldbody>"});
}

// Every rejected model above that is valid MJCF for MuJoCo would be a gap in the subset; those
// that MuJoCo itself rejects, it must reject too (so our rule is MuJoCo's, not a new one).
TEST(MjcfLoaderErrors, MuJoCoRejectsTheSameModels) {
  for (const std::string& xml :
       {in_body("<joint range=\"-10 10\"/>"), in_body("<joint range=\"10 -10\" limited=\"true\"/>"),
        in_body("<geom size=\"0.1\" condim=\"2\"/>"),
        in_body("<geom type=\"sphere\" size=\"0.1\" fromto=\"0 0 0 1 1 1\"/>"),
        in_body("<geom type=\"capsule\" size=\"0.1\"/>"),
        in_body("<geom type=\"box\" size=\"1 2 x\"/>"), in_body("<geom size=\"0.1\" pos=\"1 2\"/>"),
        std::string("<mujoco><worldbody><body><joint/></body></worldbody></mujoco>"),
        std::string("<mujoco><worldbody><body><geom size=\"1\"/><body><freejoint/>"
                    "<geom size=\"1\"/></body></body></worldbody></mujoco>")}) {
    char error[1000] = "";
    mjModel* m =
        mj_loadXML(write_temp_xml(xml, "mujoco_rejects").c_str(), nullptr, error, sizeof error);
    EXPECT_EQ(m, nullptr) << xml;
    if (m) mj_deleteModel(m);
  }
}

}  // namespace
}  // namespace mpyr::engine
