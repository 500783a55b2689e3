// The velocity derivative of the bias forces against central finite differences of RNE, and the
// tree-sparse LU solve against a dense solve, on the SMPL humanoid at random states (double).
#include "engine/bias_derivative.hpp"  // first: lane.hpp wraps the AVX-512 intrinsics in a pragma

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "engine/bias_forces.hpp"
#include "engine/kinematics.hpp"
#include "engine/mass_matrix.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/random.hpp"

namespace mpyr::engine {
namespace {

struct Humanoid {
  Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  TreeLayout layout = TreeLayout::build(model);
};

std::vector<double> random_state(const Model& m, std::mt19937_64& rng, std::vector<double>& qvel) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> qpos = m.qpos0;
  for (int j = 0; j < m.njoint(); ++j) {
    const int a = m.joint_qpos_adr[j];
    if (m.joint_type[j] == JointType::Hinge) qpos[a] = 0.8 * normal(rng);
    if (m.joint_type[j] == JointType::Free) {
      double q[4] = {normal(rng), normal(rng), normal(rng), normal(rng)};
      const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (int k = 0; k < 4; ++k) qpos[a + 3 + k] = q[k] / n;
    }
  }
  qvel.resize(m.nv);
  for (double& v : qvel) v = 5.0 * normal(rng);
  return qpos;
}

// Kinematics and body velocities of the humanoid at (qpos, qvel).
struct MotionState {
  Kinematics<double> kin;
  Velocities<double> vel;
};

MotionState motion_state(const Humanoid& h, const std::vector<double>& qpos, const std::vector<double>& qvel) {
  MotionState state;
  state.kin.resize(h.model);
  state.vel.resize(h.model);
  forward_kinematics(h.model, h.layout, qpos.data(), state.kin);
  body_velocities(h.model, state.kin, qvel.data(), state.vel);
  return state;
}

std::vector<double> bias_at(const Humanoid& h, const std::vector<double>& qpos, const std::vector<double>& qvel) {
  const MotionState state = motion_state(h, qpos, qvel);
  std::vector<Force<double>> body_force(h.model.nbody());
  std::vector<double> bias(h.model.nv);
  bias_forces(h.model, state.kin, state.vel, qvel.data(), body_force.data(), bias.data());
  return bias;
}

Eigen::MatrixXd dense(const TreeLayout& t, const std::vector<double>& lower, const std::vector<double>& upper) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(t.nv, t.nv);
  for (int i = 0; i < t.nv; ++i)
    for (int p = 0; p < t.row_length[i]; ++p) {
      const int j = t.row_dofs[t.row_start[i] + p];
      a(i, j) = lower[t.row_start[i] + p];
      if (p > 0) a(j, i) = upper[t.row_start[i] + p];
    }
  return a;
}

TEST(BiasDerivative, MatchesCentralFiniteDifferencesOfRne) {
  Humanoid h;
  const Model& m = h.model;
  std::mt19937_64 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> qvel;
    const std::vector<double> qpos = random_state(m, rng, qvel);
    const MotionState state = motion_state(h, qpos, qvel);
    const Kinematics<double>& kin = state.kin;
    const Velocities<double>& vel = state.vel;
    std::vector<double> lower(h.layout.nnz(), 0.0), upper(h.layout.nnz(), 0.0);
    BiasDerivativeScratch<double> scratch;
    scratch.resize(m);
    add_bias_velocity_derivative(m, h.layout, kin, vel, qvel.data(), 1.0, lower.data(), upper.data(), scratch);
    const Eigen::MatrixXd analytic = dense(h.layout, lower, upper);

    Eigen::MatrixXd numeric(m.nv, m.nv);
    const double eps = 1e-6;
    for (int j = 0; j < m.nv; ++j) {
      std::vector<double> plus = qvel, minus = qvel;
      plus[j] += eps;
      minus[j] -= eps;
      const auto bp = bias_at(h, qpos, plus), bm = bias_at(h, qpos, minus);
      for (int i = 0; i < m.nv; ++i) numeric(i, j) = (bp[i] - bm[i]) / (2 * eps);
    }
    worst = std::max(worst, (analytic - numeric).cwiseAbs().maxCoeff() / numeric.cwiseAbs().maxCoeff());
  }
  std::printf("d(bias)/d(qvel) vs central differences: max relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(TreeSparseLu, SolvesLikeADenseLu) {
  Humanoid h;
  const Model& m = h.model;
  std::mt19937_64 rng(11);
  std::vector<double> qvel;
  const std::vector<double> qpos = random_state(m, rng, qvel);
  const MotionState state = motion_state(h, qpos, qvel);
  const Kinematics<double>& kin = state.kin;
  const Velocities<double>& vel = state.vel;
  std::vector<SpatialInertia<double>> composite(m.nbody());
  std::vector<double> lower(h.layout.nnz());
  mass_matrix(m, h.layout, kin, composite.data(), lower.data());
  std::vector<double> upper = lower;
  BiasDerivativeScratch<double> scratch;
  scratch.resize(m);
  add_bias_velocity_derivative(m, h.layout, kin, vel, qvel.data(), 1.0 / 120.0, lower.data(), upper.data(), scratch);
  const Eigen::MatrixXd a = dense(h.layout, lower, upper);
  ASSERT_GT((a - a.transpose()).cwiseAbs().maxCoeff(), 1e-6);  // really nonsymmetric
  Eigen::VectorXd b(m.nv);
  for (int i = 0; i < m.nv; ++i) b[i] = random_normal(3, 0, 0, i);
  const Eigen::VectorXd expected = a.partialPivLu().solve(b);
  factorize_lu(h.layout, lower.data(), upper.data());
  std::vector<double> x(b.data(), b.data() + m.nv);
  solve_lu(h.layout, lower.data(), upper.data(), x.data());
  double err = 0.0;
  for (int i = 0; i < m.nv; ++i) err = std::max(err, std::fabs(x[i] - expected[i]));
  EXPECT_LT(err / expected.cwiseAbs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace mpyr::engine
