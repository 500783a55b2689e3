// Smooth dynamics (contacts and limits off) against MuJoCo 2.2.2 on the bundled SMPL humanoid, in
// double: body poses, mass matrix, bias forces and forward-dynamics accelerations at random states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "engine/bias_forces.hpp"
#include "engine/factorization.hpp"
#include "engine/kinematics.hpp"
#include "engine/mass_matrix.hpp"
#include "tests/support/mujoco_reference.hpp"

namespace mpyr::engine {
namespace {

std::string humanoid_path() {
  const char* override_path = std::getenv("MPYR_TEST_MJCF");
  return override_path ? override_path : std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml";
}

double relative_error(const std::vector<double>& ours, const std::vector<double>& reference) {
  double diff = 0.0, scale = 0.0;
  for (size_t i = 0; i < ours.size(); ++i) {
    diff = std::max(diff, std::fabs(ours[i] - reference[i]));
    scale = std::max(scale, std::fabs(reference[i]));
  }
  return diff / std::max(scale, 1e-300);
}

struct Fixture {
  testing::MjModelPtr mj = testing::load_mujoco(humanoid_path());
  testing::MjDataPtr data{mj_makeData(mj.get())};
  Model model = testing::model_from_mujoco(mj.get());
  TreeLayout layout = TreeLayout::build(model);
  Kinematics<double> kin;
  Velocities<double> vel;
  std::vector<SpatialInertia<double>> composite;
  std::vector<Force<double>> body_force;
  Fixture() {
    kin.resize(model);
    vel.resize(model);
    composite.resize(model.nbody());
    body_force.resize(model.nbody());
    mj->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;
  }

  void randomize(std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> angle(-1.2, 1.2);
    for (int j = 0; j < mj->njnt; ++j) {
      const int a = mj->jnt_qposadr[j];
      if (mj->jnt_type[j] == mjJNT_FREE) {
        for (int k = 0; k < 3; ++k) data->qpos[a + k] = 2.0 * normal(rng);
        double q[4] = {normal(rng), normal(rng), normal(rng), normal(rng)};
        mju_normalize4(q);
        for (int k = 0; k < 4; ++k) data->qpos[a + 3 + k] = q[k];
      } else {
        data->qpos[a] = angle(rng);
      }
    }
    for (int i = 0; i < mj->nv; ++i) data->qvel[i] = 2.0 * normal(rng);
    for (int i = 0; i < mj->nv; ++i) data->qfrc_applied[i] = 20.0 * normal(rng);
    mj_forward(mj.get(), data.get());
  }
};

TEST(DynamicsVsMuJoCo, PosesMassMatrixBiasAndAccelerationAtRandomStates) {
  Fixture f;
  const Model& m = f.model;
  ASSERT_EQ(m.nv, f.mj->nv);
  std::mt19937_64 rng(20261212);
  double worst_pose = 0, worst_mass = 0, worst_bias = 0, worst_acc = 0;
  const int states = 120;
  for (int s = 0; s < states; ++s) {
    f.randomize(rng);
    std::vector<double> qpos(f.data->qpos, f.data->qpos + m.nq), qvel(f.data->qvel, f.data->qvel + m.nv);
    forward_kinematics(m, f.layout, qpos.data(), f.kin);
    body_velocities(m, f.kin, qvel.data(), f.vel);

    std::vector<double> pose_ours, pose_mj;
    for (int b = 1; b < m.nbody(); ++b) {
      for (int k = 0; k < 3; ++k) {
        pose_mj.push_back(f.data->xpos[3 * b + k]);
        pose_mj.push_back(f.data->xipos[3 * b + k]);
      }
      const auto& p = f.kin.body_pos[b];
      const auto& c = f.kin.body_com[b];
      pose_ours.insert(pose_ours.end(), {p.x, c.x, p.y, c.y, p.z, c.z});
      for (int k = 0; k < 9; ++k) {
        pose_mj.push_back(f.data->xmat[9 * b + k]);
        pose_ours.push_back(f.kin.body_rot[b].m[k]);
      }
    }
    worst_pose = std::max(worst_pose, relative_error(pose_ours, pose_mj));

    std::vector<double> sparse(f.layout.nnz());
    mass_matrix(m, f.layout, f.kin, f.composite.data(), sparse.data());
    std::vector<double> dense(m.nv * m.nv, 0.0), dense_mj(m.nv * m.nv);
    for (int i = 0; i < m.nv; ++i)
      for (int p = 0; p < f.layout.row_length[i]; ++p) {
        const int j = f.layout.row_dofs[f.layout.row_start[i] + p];
        dense[i * m.nv + j] = dense[j * m.nv + i] = sparse[f.layout.row_start[i] + p];
      }
    mj_fullM(f.mj.get(), dense_mj.data(), f.data->qM);
    worst_mass = std::max(worst_mass, relative_error(dense, dense_mj));

    std::vector<double> bias(m.nv);
    bias_forces(m, f.kin, f.vel, qvel.data(), f.body_force.data(), bias.data());
    worst_bias = std::max(worst_bias, relative_error(bias, std::vector<double>(f.data->qfrc_bias, f.data->qfrc_bias + m.nv)));

    std::vector<double> acc(m.nv);
    for (int i = 0; i < m.nv; ++i) acc[i] = f.data->qfrc_applied[i] - bias[i];
    factorize_ldl(f.layout, sparse.data());
    solve_ldl(f.layout, sparse.data(), acc.data());
    worst_acc = std::max(worst_acc, relative_error(acc, std::vector<double>(f.data->qacc, f.data->qacc + m.nv)));
  }
  RecordProperty("worst_pose", std::to_string(worst_pose));
  std::printf("relative error vs MuJoCo over %d states: pose %.2e, M %.2e, bias %.2e, qacc %.2e\n", states,
              worst_pose, worst_mass, worst_bias, worst_acc);
  EXPECT_LT(worst_pose, 1e-8);
  EXPECT_LT(worst_mass, 1e-8);
  EXPECT_LT(worst_bias, 1e-8);
  EXPECT_LT(worst_acc, 1e-8);
}

}  // namespace
}  // namespace mpyr::engine
