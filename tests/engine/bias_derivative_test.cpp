// The velocity derivative of the bias forces against central finite differences of RNE (the
// recursive path and the column-by-column one, on the SMPL humanoid and on a chain with ball
// joints), and the tree-sparse LU solve against a dense solve, at random states (double).
#include "engine/bias_derivative.hpp"  // first: lane.hpp wraps the AVX-512 intrinsics in a pragma

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <utility>

#include "engine/bias_forces.hpp"
#include "engine/kinematics.hpp"
#include "engine/mass_matrix.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/random.hpp"

namespace mpyr::engine {
namespace {

// A model and its tree layout (the SMPL humanoid by default).
struct Humanoid {
  Model model;
  TreeLayout layout;
  explicit Humanoid(Model m = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"))
      : model(std::move(m)), layout(TreeLayout::build(model)) {}
};

// Kinematics and body velocities of the model at (qpos, qvel).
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

// Ball joints below a hinge, two hinges on one body, a free root: every branch of the dof rules.
constexpr const char* kBallChainXml = R"(<mujoco>
  <worldbody>
    <body name="torso" pos="0 0 1">
      <freejoint/>
      <geom type="capsule" fromto="0 0 -0.2 0 0 0.2" size="0.1"/>
      <body name="upper" pos="0.2 0 0.1">
        <joint name="shoulder" type="ball"/>
        <geom type="capsule" fromto="0 0 0 0.3 0.05 0" size="0.05"/>
        <body name="lower" pos="0.3 0.05 0">
          <joint name="elbow_a" type="hinge" axis="0 1 0"/>
          <joint name="elbow_b" type="hinge" axis="0.3 0 1"/>
          <geom type="capsule" fromto="0 0 0 0.25 0 -0.04" size="0.04"/>
          <body name="hand" pos="0.25 0 -0.04">
            <joint name="wrist" type="ball"/>
            <geom type="box" size="0.05 0.03 0.02" pos="0.05 0 0"/>
          </body>
        </body>
      </body>
      <body name="leg" pos="0 0.1 -0.25">
        <joint name="hip" type="hinge" axis="1 0 0"/>
        <geom type="capsule" fromto="0 0 0 0 0.02 -0.4" size="0.06"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

std::vector<double> random_state(const Model& m, std::mt19937_64& rng, std::vector<double>& qvel) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> qpos = m.qpos0;
  for (int j = 0; j < m.njoint(); ++j) {
    const int a = m.joint_qpos_adr[j];
    if (m.joint_type[j] == JointType::Hinge) qpos[a] = 0.8 * normal(rng);
    if (m.joint_type[j] != JointType::Hinge) {  // a random orientation (after the position of a free joint)
      const int q0 = a + (m.joint_type[j] == JointType::Free ? 3 : 0);
      double q[4] = {normal(rng), normal(rng), normal(rng), normal(rng)};
      const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      for (int k = 0; k < 4; ++k) qpos[q0 + k] = q[k] / n;
    }
  }
  qvel.resize(m.nv);
  for (double& v : qvel) v = 5.0 * normal(rng);
  return qpos;
}

enum class Path { Recursive, Columns };

// max over 20 random states of |analytic - numeric| / max |numeric|, and of the two analytic paths'
// difference relative to the same scale
struct Agreement {
  double with_differences = 0.0, between_paths = 0.0;
};

Agreement check_against_differences(const Humanoid& h, uint64_t seed) {
  const Model& m = h.model;
  std::mt19937_64 rng(seed);
  Agreement worst;
  std::vector<SpatialInertia<double>> composite(m.nbody());
  std::vector<double> mass(h.layout.nnz());
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> qvel;
    const std::vector<double> qpos = random_state(m, rng, qvel);
    const MotionState state = motion_state(h, qpos, qvel);
    mass_matrix(m, h.layout, state.kin, composite.data(), mass.data());
    BiasDerivativeScratch<double> scratch;
    scratch.resize(m);
    EXPECT_TRUE(scratch.recursive);
    Eigen::MatrixXd analytic[2];
    for (const Path path : {Path::Recursive, Path::Columns}) {
      std::vector<double> lower(h.layout.nnz(), 0.0), upper(h.layout.nnz(), 0.0);
      if (path == Path::Recursive)
        add_bias_velocity_derivative(m, h.layout, state.kin, state.vel, composite.data(), qvel.data(), 1.0,
                                     lower.data(), upper.data(), scratch);
      else
        add_bias_velocity_derivative_by_columns(m, h.layout, state.kin, state.vel, qvel.data(), 1.0, lower.data(),
                                                upper.data(), scratch);
      analytic[static_cast<int>(path)] = dense(h.layout, lower, upper);
    }
    Eigen::MatrixXd numeric(m.nv, m.nv);
    const double eps = 1e-6;
    for (int j = 0; j < m.nv; ++j) {
      std::vector<double> plus = qvel, minus = qvel;
      plus[j] += eps;
      minus[j] -= eps;
      const auto bp = bias_at(h, qpos, plus), bm = bias_at(h, qpos, minus);
      for (int i = 0; i < m.nv; ++i) numeric(i, j) = (bp[i] - bm[i]) / (2 * eps);
    }
    const double scale = numeric.cwiseAbs().maxCoeff();
    for (const Eigen::MatrixXd& a : analytic)
      worst.with_differences = std::max(worst.with_differences, (a - numeric).cwiseAbs().maxCoeff() / scale);
    worst.between_paths = std::max(worst.between_paths, (analytic[0] - analytic[1]).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

// Central differences with eps 1e-6 carry about 1e-9 of relative error here (truncation and
// rounding); 1e-6 leaves room for states with larger third derivatives. The two analytic paths
// differ only in the order of the same sums: 1e-12.
TEST(BiasDerivative, MatchesCentralFiniteDifferencesOfRne) {
  const Agreement worst = check_against_differences(Humanoid{}, 7);
  std::printf("SMPL humanoid, d(bias)/d(qvel) vs central differences: max relative error %.2e; "
              "recursive vs columns %.2e\n",
              worst.with_differences, worst.between_paths);
  EXPECT_LT(worst.with_differences, 1e-6);
  EXPECT_LT(worst.between_paths, 1e-12);
}

TEST(BiasDerivative, BallJointsAndSharedBodiesMatchDifferences) {
  const Humanoid chain(load_mjcf_string(kBallChainXml, "ball_chain.xml"));
  const Agreement worst = check_against_differences(chain, 21);
  std::printf("ball chain: max relative error %.2e; recursive vs columns %.2e\n", worst.with_differences,
              worst.between_paths);
  EXPECT_LT(worst.with_differences, 1e-6);
  EXPECT_LT(worst.between_paths, 1e-12);
}

// The float lanes of the recursive path against the double reference, lane by lane.
TEST(BiasDerivative, FloatLanesMatchTheDoublePath) {
  Humanoid h;
  const Model& m = h.model;
  constexpr int W = lane_width<FloatPack>;
  std::mt19937_64 rng(5);
  std::vector<std::vector<double>> qpos(W), qvel(W);
  for (int lane = 0; lane < W; ++lane) qpos[lane] = random_state(m, rng, qvel[lane]);
  std::vector<FloatPack> qpos_pack(m.nq), qvel_pack(m.nv);
  for (int k = 0; k < m.nq; ++k)
    for (int lane = 0; lane < W; ++lane) lane_set(qpos_pack[k], lane, static_cast<float>(qpos[lane][k]));
  for (int k = 0; k < m.nv; ++k)
    for (int lane = 0; lane < W; ++lane) lane_set(qvel_pack[k], lane, static_cast<float>(qvel[lane][k]));
  Kinematics<FloatPack> kin;
  Velocities<FloatPack> vel;
  kin.resize(m);
  vel.resize(m);
  forward_kinematics(m, h.layout, qpos_pack.data(), kin);
  body_velocities(m, kin, qvel_pack.data(), vel);
  std::vector<SpatialInertia<FloatPack>> composite(m.nbody());
  std::vector<FloatPack> mass(h.layout.nnz());
  mass_matrix(m, h.layout, kin, composite.data(), mass.data());
  std::vector<FloatPack> lower(h.layout.nnz(), splat<FloatPack>(0.0)), upper = lower;
  BiasDerivativeScratch<FloatPack> scratch;
  scratch.resize(m);
  add_bias_velocity_derivative(m, h.layout, kin, vel, composite.data(), qvel_pack.data(), 1.0, lower.data(),
                               upper.data(), scratch);
  double worst = 0.0;
  for (int lane = 0; lane < W; ++lane) {
    // the double reference at the float-rounded state
    std::vector<double> q(m.nq), v(m.nv);
    for (int k = 0; k < m.nq; ++k) q[k] = static_cast<float>(qpos[lane][k]);
    for (int k = 0; k < m.nv; ++k) v[k] = static_cast<float>(qvel[lane][k]);
    const MotionState state = motion_state(h, q, v);
    std::vector<double> lo(h.layout.nnz(), 0.0), up(h.layout.nnz(), 0.0);
    BiasDerivativeScratch<double> s;
    s.resize(m);
    add_bias_velocity_derivative_by_columns(m, h.layout, state.kin, state.vel, v.data(), 1.0, lo.data(), up.data(), s);
    std::vector<double> lo_f(h.layout.nnz()), up_f(h.layout.nnz());
    for (int k = 0; k < h.layout.nnz(); ++k) {
      lo_f[k] = lane_get(lower[k], lane);
      up_f[k] = lane_get(upper[k], lane);
    }
    const Eigen::MatrixXd ref = dense(h.layout, lo, up), got = dense(h.layout, lo_f, up_f);
    worst = std::max(worst, (got - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
  }
  std::printf("float lanes vs double: max relative error %.2e\n", worst);
  // float rounding of sums over up to 24 bodies of terms of the scale: a few 1e-6
  EXPECT_LT(worst, 1e-4);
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
  add_bias_velocity_derivative(m, h.layout, kin, vel, composite.data(), qvel.data(), 1.0 / 120.0, lower.data(),
                               upper.data(), scratch);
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
