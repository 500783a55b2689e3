// Physics sanity of the full step() pipeline against closed-form physics: free fall against the
// exact semi-implicit Euler sequence, energy of an undamped hinge chain computed independently of
// the integrator, and the normal force of bodies settled on the ground against their weight.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "engine/kinematics.hpp"
#include "engine/mass_matrix.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::engine {
namespace {

constexpr double kGravity = 9.81;

// These tests step one block at a time; an OpenMP team per step only adds barrier waits (which
// on a loaded machine cost milliseconds each), so they run on one thread.
const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

// ---------------------------------------------------------------------------------------------
// Free fall. Semi-implicit Euler with a = -g: v_n = v_0 - g h n, z_n = z_{n-1} + h v_n, so
// z_n = z_0 + v_0 h n - g h^2 (1 + 2 + ... + n) = z_0 + v_0 h n - g h^2 n (n + 1) / 2.
// (Explicit Euler would give n (n - 1) / 2, the continuous solution n^2 / 2: the test tells them
// apart by g h^2 n / 2 = 4 cm after 1 s at h = 1/120.)

const char* kFreeBodyXml = R"(
<mujoco model="free fall">
  <worldbody>
    <body name="ball" pos="0.5 -0.25 10">
      <freejoint name="root"/>
      <geom name="ball" type="sphere" size="0.1" density="1000"/>
    </body>
  </worldbody>
</mujoco>)";

struct FreeFallCase {
  double h;
  int steps;
};

template <class Real>
void check_free_fall(const FreeFallCase& c, double position_tol, double velocity_tol,
                     double angular_tol) {
  StepConfig config;
  config.timestep = c.h;
  config.contacts = false;
  Simulator<Real> sim(load_mjcf_string(kFreeBodyXml, "free_fall.xml"), config);
  ASSERT_EQ(sim.model().nq, 7);
  ASSERT_EQ(sim.model().nv, 6);
  auto state = sim.make_state(Simulator<Real>::kLaneWidth);
  const double x0 = 0.5, y0 = -0.25, z0 = 10.0;
  const double vx = 1.5, vy = -0.5, vz = 2.0;
  // Spin about a fixed body axis: a sphere has isotropic inertia, so there is no gyroscopic torque
  // and the body-frame angular velocity stays constant (axis 0.6, 0, 0.8 at 3 rad/s).
  const double wx = 1.8, wy = 0.0, wz = 2.4;
  for (int e = 0; e < state.num_envs; ++e) {
    state.v(0, e) = static_cast<Real>(vx);
    state.v(1, e) = static_cast<Real>(vy);
    state.v(2, e) = static_cast<Real>(vz);
    state.v(3, e) = static_cast<Real>(wx);
    state.v(4, e) = static_cast<Real>(wy);
    state.v(5, e) = static_cast<Real>(wz);
  }
  double worst_z = 0.0;
  for (int n = 1; n <= c.steps; ++n) {
    sim.step(state);
    const double expected_z = z0 + vz * c.h * n - kGravity * c.h * c.h * n * (n + 1) / 2.0;
    for (int e = 0; e < state.num_envs; ++e)
      worst_z = std::max(worst_z, std::fabs(state.q(2, e) - expected_z));
  }
  const int n = c.steps;
  const double speed = std::sqrt(wx * wx + wy * wy + wz * wz);
  const double half = 0.5 * speed * c.h * n;  // q_n = q_0 * exp(h w / 2)^n, q_0 = identity
  const double quat_expected[4] = {std::cos(half), std::sin(half) * wx / speed,
                                   std::sin(half) * wy / speed, std::sin(half) * wz / speed};
  for (int e = 0; e < state.num_envs; ++e) {
    EXPECT_EQ(state.flagged[e], 0);
    EXPECT_NEAR(state.q(0, e), x0 + vx * c.h * n, position_tol);
    EXPECT_NEAR(state.q(1, e), y0 + vy * c.h * n, position_tol);
    EXPECT_NEAR(state.v(0, e), vx, velocity_tol);
    EXPECT_NEAR(state.v(1, e), vy, velocity_tol);
    EXPECT_NEAR(state.v(2, e), vz - kGravity * c.h * n, velocity_tol);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(state.v(3 + k, e),
                  (k == 0   ? wx
                   : k == 1 ? wy
                            : wz),
                  angular_tol)
          << "omega " << k;
    }
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(state.q(3 + k, e), quat_expected[k], angular_tol) << "quat " << k;
  }
  std::printf("free fall (%s, h=%.6f, %d steps): worst |z - z_exact| = %.3e m\n",
              sizeof(Real) == 8 ? "double" : "float", c.h, c.steps, worst_z);
  EXPECT_LT(worst_z, position_tol);
}

TEST(PhysicsSanity, FreeFallMatchesSemiImplicitEulerDouble) {
  for (const FreeFallCase c :
       {FreeFallCase{1.0 / 120.0, 120}, FreeFallCase{0.01, 100}, FreeFallCase{1e-3, 1000}}) {
    check_free_fall<double>(c, 1e-9, 1e-9, 1e-9);
  }
}

TEST(PhysicsSanity, FreeFallMatchesSemiImplicitEulerFloat) {
  // Float rounding of z += h v over n steps at |z| <= 12 m: at most about n ulp(12 m) = n * 1e-6 m
  // in the worst case; the bound below is 1e-4 m at n = 120 (the discretisation signature being
  // checked is 4 cm, so the test still separates the integrators by a factor of 400). The spin
  // picks up float rounding through the rotated inertia (measured 1.1e-5 rad/s of 3 rad/s after
  // 1 s), hence a separate bound for the angular velocity and the orientation.
  for (const FreeFallCase c : {FreeFallCase{1.0 / 120.0, 120}, FreeFallCase{0.01, 100}}) {
    check_free_fall<float>(c, 1e-4, 1e-5, 1e-4);
  }
}

// Free-floating humanoid: joint torques (PD, passive, limits) are internal forces, so whatever the
// limbs do, the centre of mass falls like a point mass and total linear momentum changes only by
// m g per unit time. The step keeps this only approximately: the free-joint rows of the equations
// of motion are Newton's law for the whole body at the start of the step, but the momentum after
// it is m J_com(q_{n+1}) v_{n+1}, and J_com moves within the step, so each step makes an error of
// about m h^2 dJ_com/dt qacc, which for PD-driven limbs (qacc of thousands of rad/s^2 after a
// target jump) is large. It vanishes as h -> 0, which separates it from a dynamics error (a torque
// that is not internal gives a com error that does not shrink with h).
// Limbs are driven by random PD targets (std 0.05 rad, resampled every 1/30 s at every step size)
// for 1 s without contacts. Measured (double, max over 4 envs, 1 s, x/y/z): dt 1/120 8.8e-2 m,
// 1/480 1.4e-2 m, 1/1920 1.3e-3 m: it falls faster than h, and roughly with the square of the
// target amplitude (std 0.3 rad, the stability scenario's, gives 1.9 m at dt 1/120: see
// docs/physics.md).
template <class Real>
double free_floating_com_error(int refinement) {
  StepConfig config;
  config.contacts = false;
  config.timestep = 1.0 / (120.0 * refinement);
  const Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  Simulator<Real> sim(model, config);
  const int envs = 4;
  auto state = sim.make_state(envs);
  const TreeLayout layout = TreeLayout::build(model);
  Kinematics<double> kin;
  kin.resize(model);
  auto com = [&](int env) {
    std::vector<double> qpos(model.nq);
    for (int i = 0; i < model.nq; ++i) qpos[i] = state.q(i, env);
    forward_kinematics(model, layout, qpos.data(), kin);
    std::array<double, 3> c{0, 0, 0};
    for (int b = 1; b < model.nbody(); ++b) {
      c[0] += model.body_mass[b] * kin.body_com[b].x / model.total_mass();
      c[1] += model.body_mass[b] * kin.body_com[b].y / model.total_mass();
      c[2] += model.body_mass[b] * kin.body_com[b].z / model.total_mass();
    }
    return c;
  };
  std::vector<std::array<double, 3>> start;
  for (int e = 0; e < envs; ++e) start.push_back(com(e));
  PdScenario scenario;
  scenario.target_std = 0.05;
  scenario.resample_every = 4 * refinement;
  double worst = 0.0, limb_motion = 0.0;
  const int steps = 120 * refinement;  // 1 s
  const double h = config.timestep;
  for (int n = 1; n <= steps; ++n) {
    update_pd_targets(sim.model(), scenario, state);
    sim.step(state);
    for (int e = 0; e < envs; ++e) {
      const auto c = com(e);
      const double fall =
          kGravity * h * h * n * (n + 1) / 2.0;  // the point-mass sequence, as above
      worst = std::max({worst, std::fabs(c[0] - start[e][0]), std::fabs(c[1] - start[e][1]),
                        std::fabs(c[2] - (start[e][2] - fall))});
      limb_motion = std::max(limb_motion, std::fabs(double(state.q(7, e)) - model.qpos0[7]));
    }
  }
  for (int e = 0; e < envs; ++e) EXPECT_EQ(state.flagged[e], 0);
  std::printf(
      "free-floating humanoid (%s, dt 1/%d): max com deviation from free fall over 1 s %.3e m "
      "(a hip moved up to %.3f rad)\n",
      sizeof(Real) == 8 ? "double" : "float", 120 * refinement, worst, limb_motion);
  EXPECT_GT(limb_motion, 0.05);  // the limbs really move
  return worst;
}

TEST(PhysicsSanity, FreeFloatingHumanoidComFallsFreelyUpToDiscretisation) {
  const double coarse = free_floating_com_error<double>(1);
  const double medium = free_floating_com_error<double>(4);
  const double fine = free_floating_com_error<double>(16);
  const double coarse_float = free_floating_com_error<float>(1);
  EXPECT_LT(coarse, 0.13);
  EXPECT_LT(coarse_float, 0.13);
  EXPECT_LT(medium, coarse / 3.0);
  EXPECT_LT(fine, medium / 3.0);
  EXPECT_LT(fine, 2e-3);
}

// ---------------------------------------------------------------------------------------------
// Undamped hinge chain. Energy is computed outside the integrator: kinetic 1/2 v^T M v with the
// CRBA mass matrix (validated against MuJoCo in dynamics_mujoco_test.cpp) and potential
// sum_b m_b g z_com,b from forward kinematics.

const char* kChainXml = R"(
<mujoco model="four-link chain">
  <compiler angle="radian"/>
  <worldbody>
    <body name="link1" pos="0 0 2">
      <joint name="j1" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.04" density="1000"/>
      <body name="link2" pos="0 0 -0.4">
        <joint name="j2" type="hinge" axis="1 0 0"/>
        <geom type="capsule" fromto="0 0 0 0.05 0 -0.35" size="0.035" density="1000"/>
        <body name="link3" pos="0.05 0 -0.35">
          <joint name="j3" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0.04 -0.3" size="0.03" density="1000"/>
          <body name="link4" pos="0 0.04 -0.3">
            <joint name="j4" type="hinge" axis="0.6 0.8 0"/>
            <geom type="box" pos="0 0 -0.12" size="0.05 0.03 0.12" density="1000"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

struct EnergyMeter {
  const Model& model;
  TreeLayout layout = TreeLayout::build(model);
  Kinematics<double> kin;
  std::vector<SpatialInertia<double>> composite;
  std::vector<double> sparse;
  explicit EnergyMeter(const Model& m) : model(m) {
    kin.resize(model);
    composite.resize(model.nbody());
    sparse.resize(layout.nnz());
  }
  double potential(const std::vector<double>& qpos) {
    forward_kinematics(model, layout, qpos.data(), kin);
    double energy = 0.0;
    for (int b = 1; b < model.nbody(); ++b) {
      const auto& c = kin.body_com[b];
      energy -= model.body_mass[b] *
                (model.gravity[0] * c.x + model.gravity[1] * c.y + model.gravity[2] * c.z);
    }
    return energy;
  }
  double kinetic(const std::vector<double>& qpos, const std::vector<double>& qvel) {
    forward_kinematics(model, layout, qpos.data(), kin);
    mass_matrix(model, layout, kin, composite.data(), sparse.data());
    double twice = 0.0;
    for (int i = 0; i < model.nv; ++i) {
      for (int p = 0; p < layout.row_length[i]; ++p) {
        const int j = layout.row_dofs[layout.row_start[i] + p];
        const double m = sparse[layout.row_start[i] + p];
        twice += (i == j ? 1.0 : 2.0) * m * qvel[i] * qvel[j];
      }
    }
    return 0.5 * twice;
  }
};

struct EnergyRecord {
  std::vector<double> energy;  // E(t_n) - E(0) after each step n, J
  double scale = 0.0;          // E(0) - E_rest: the energy available to the motion, J
  bool flagged = false;
  double max_gain() const {
    return energy.empty() ? 0.0 : std::max(0.0, *std::max_element(energy.begin(), energy.end()));
  }
  double max_loss() const {
    return energy.empty() ? 0.0 : std::max(0.0, -*std::min_element(energy.begin(), energy.end()));
  }
  // |mean over the last second - mean over the first second|, J: the secular part of the error.
  double drift(int per_second) const {
    double first = 0.0, last = 0.0;
    for (int n = 0; n < per_second; ++n) {
      first += energy[n] / per_second;
      last += energy[energy.size() - 1 - n] / per_second;
    }
    return last - first;
  }
};

const double kChainStart[4] = {1.2, -0.7, 1.5, 0.9};  // rad: large angles, chaotic regime

template <class Real>
EnergyRecord chain_energy(double h, double seconds, bool implicit_coriolis,
                          double amplitude = 1.0) {
  StepConfig config;
  config.timestep = h;
  config.contacts = false;
  config.joint_limits = false;
  config.implicit_coriolis = implicit_coriolis;
  Simulator<Real> sim(load_mjcf_string(kChainXml, "chain.xml"), config);
  const Model& model = sim.model();
  EXPECT_EQ(model.nv, 4);
  EXPECT_EQ(model.nu(), 0);
  auto state = sim.make_state(1);
  for (int lane = 0; lane < state.stride; ++lane)
    for (int i = 0; i < 4; ++i) state.q(i, lane) = static_cast<Real>(amplitude * kChainStart[i]);

  EnergyMeter meter(model);
  std::vector<double> qpos(model.nq), qvel(model.nv, 0.0);
  auto energy = [&]() {
    for (int i = 0; i < model.nq; ++i) qpos[i] = state.q(i, 0);
    for (int i = 0; i < model.nv; ++i) qvel[i] = state.v(i, 0);
    return meter.kinetic(qpos, qvel) + meter.potential(qpos);
  };
  EnergyRecord r;
  const double e0 = energy();
  r.scale = e0 - meter.potential(model.qpos0);
  const int steps = static_cast<int>(std::lround(seconds / h));
  for (int n = 1; n <= steps && !r.flagged; ++n) {
    sim.step(state);
    r.flagged = state.flagged[0] != 0;
    r.energy.push_back(energy() - e0);
  }
  return r;
}

// The same chain in MuJoCo 2.2.2 (loading the same XML), with its energy from mj_energyPos/Vel.
EnergyRecord mujoco_chain_energy(double h, double seconds, int integrator, double amplitude = 1.0) {
  const std::string path = mpyr::testing::temp_path("mpyr_physics_sanity_test", "chain.xml");
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    EXPECT_NE(f, nullptr);
    std::fputs(kChainXml, f);
    std::fclose(f);
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  EXPECT_NE(m, nullptr) << error;
  EnergyRecord r;
  if (!m) return r;
  m->opt.timestep = h;
  m->opt.integrator = integrator;
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;
  m->opt.enableflags |= mjENBL_ENERGY;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const double rest = d->energy[0] + d->energy[1];
  for (int i = 0; i < 4; ++i) d->qpos[i] = amplitude * kChainStart[i];
  mj_forward(m, d);
  const double e0 = d->energy[0] + d->energy[1];
  r.scale = e0 - rest;
  const int steps = static_cast<int>(std::lround(seconds / h));
  for (int n = 1; n <= steps; ++n) {
    mj_step(m, d);
    mj_forward(m, d);  // energy of the stepped state
    r.energy.push_back(d->energy[0] + d->energy[1] - e0);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return r;
}

double max_difference(const EnergyRecord& a, const EnergyRecord& b) {
  double worst = 0.0;
  const size_t n = std::min(a.energy.size(), b.energy.size());
  for (size_t i = 0; i < n; ++i) worst = std::max(worst, std::fabs(a.energy[i] - b.energy[i]));
  return worst;
}

void print_energy(const char* label, const EnergyRecord& r, int per_second) {
  std::printf(
      "%-34s scale %.3f J, %zu steps%s: max gain %.3e, max loss %.3e, drift %.3e (relative to "
      "scale)\n",
      label, r.scale, r.energy.size(), r.flagged ? " (FLAGGED)" : "", r.max_gain() / r.scale,
      r.max_loss() / r.scale, r.flagged ? 0.0 : r.drift(per_second) / r.scale);
}

// The energy tests start the chain at 0.4 x kChainStart (up to 0.6 rad): large enough for strongly
// nonlinear, coupled motion (energy scale 7.4 J), small enough to stay out of the chaotic regime,
// so that the numbers do not hinge on rounding.
constexpr double kChainAmplitude = 0.4;

// Our engine's energy follows MuJoCo's on the same model with the matching integrator: with
// implicit Coriolis (the default) MuJoCo's mjINT_IMPLICIT (M + h d(bias)/dv, as in MuJoCo 2.2.2),
// without it mjINT_EULER (semi-implicit Euler). This pins down that the energy behaviour below is
// the integrator's, not a dynamics error. Measured: at most 5e-13 J apart over the 10 s.
TEST(PhysicsSanity, UndampedChainEnergyMatchesMuJoCoIntegrators) {
  struct Case {
    double h;
    bool implicit_coriolis;
    int mujoco_integrator;
    const char* label;
  };
  for (const Case c : {Case{1.0 / 120.0, true, mjINT_IMPLICIT, "implicit Coriolis, dt 1/120"},
                       Case{1.0 / 1000.0, true, mjINT_IMPLICIT, "implicit Coriolis, dt 1/1000"},
                       Case{1.0 / 120.0, false, mjINT_EULER, "semi-implicit Euler, dt 1/120"},
                       Case{1.0 / 1000.0, false, mjINT_EULER, "semi-implicit Euler, dt 1/1000"}}) {
    const EnergyRecord ours = chain_energy<double>(c.h, 10.0, c.implicit_coriolis, kChainAmplitude);
    const EnergyRecord theirs =
        mujoco_chain_energy(c.h, 10.0, c.mujoco_integrator, kChainAmplitude);
    const double difference = max_difference(ours, theirs);
    std::printf("%s: max |E_ours - E_mujoco| = %.3e J over 10 s (scale %.4f J, MuJoCo %.4f J)\n",
                c.label, difference, ours.scale, theirs.scale);
    EXPECT_FALSE(ours.flagged) << c.label;
    ASSERT_EQ(ours.energy.size(), theirs.energy.size());
    EXPECT_NEAR(ours.scale, theirs.scale, 1e-9 * ours.scale) << c.label;
    EXPECT_LT(difference, 1e-9 * ours.scale) << c.label;
  }
}

// Energy bounds. Neither integrator conserves energy exactly, and both are first order: the
// secular drift over 10 s scales with h (measured: the 1/120 drift is 6-8 times the 1/1000 one,
// for a step 8.3 times longer).
// - Semi-implicit Euler (implicit_coriolis = false) is symplectic for a constant mass matrix: its
//   error then oscillates with amplitude O(h) and has no secular part. With a configuration-
//   dependent M, the velocity form v += h M(q)^-1 f(q, v), q += h v evaluates the Coriolis forces
//   at the old velocity and is not symplectic in the canonical momenta, so energy creeps up at a
//   rate O(h) (MuJoCo's mjINT_EULER gives the same numbers, see above). In the chaotic regime
//   (kChainStart at full amplitude) at dt 1/120 it gains energy until the distal link exceeds the
//   speed bound and is flagged.
// - The default, implicit Coriolis (M + h dC/dv), is a linearly implicit Euler step: it damps
//   motion at a rate O(h omega^2), so here energy decreases; it is stable at dt 1/120, where the
//   explicit treatment is not.
// Bounds: the measured values (docs/physics.md) with a margin of about 1.5x, relative to the
// motion's energy scale E(0) - E_rest. A sign error in a Coriolis term or a wrong mass matrix
// gives errors of order 1.
TEST(PhysicsSanity, UndampedChainEnergyDriftIsBounded) {
  const EnergyRecord coarse = chain_energy<double>(1.0 / 120.0, 10.0, true, kChainAmplitude);
  const EnergyRecord fine = chain_energy<double>(1.0 / 1000.0, 10.0, true, kChainAmplitude);
  const EnergyRecord euler_coarse = chain_energy<double>(1.0 / 120.0, 10.0, false, kChainAmplitude);
  const EnergyRecord euler_fine = chain_energy<double>(1.0 / 1000.0, 10.0, false, kChainAmplitude);
  print_energy("implicit Coriolis, dt 1/120", coarse, 120);
  print_energy("implicit Coriolis, dt 1/1000", fine, 1000);
  print_energy("semi-implicit Euler, dt 1/120", euler_coarse, 120);
  print_energy("semi-implicit Euler, dt 1/1000", euler_fine, 1000);
  for (const EnergyRecord* r : {&coarse, &fine, &euler_coarse, &euler_fine}) {
    EXPECT_FALSE(r->flagged);
    ASSERT_GT(r->scale, 7.0);
  }
  // Implicit Coriolis, measured: dt 1/120 gain 8.2e-3, loss 0.162; dt 1/1000 gain 9.7e-4, loss
  // 0.0239.
  EXPECT_LT(coarse.max_gain() / coarse.scale, 0.015);
  EXPECT_LT(coarse.max_loss() / coarse.scale, 0.25);
  EXPECT_LT(fine.max_gain() / fine.scale, 0.0015);
  EXPECT_LT(fine.max_loss() / fine.scale, 0.035);
  // Semi-implicit Euler, measured: dt 1/120 gain 0.186, loss 0.011; dt 1/1000 gain 0.0246,
  // loss 1.3e-3.
  EXPECT_LT(euler_coarse.max_gain() / euler_coarse.scale, 0.28);
  EXPECT_LT(euler_coarse.max_loss() / euler_coarse.scale, 0.02);
  EXPECT_LT(euler_fine.max_gain() / euler_fine.scale, 0.035);
  EXPECT_LT(euler_fine.max_loss() / euler_fine.scale, 0.002);
  // First order: the drift shrinks with h.
  const double implicit_order = coarse.drift(120) / fine.drift(1000);
  const double euler_order = euler_coarse.drift(120) / euler_fine.drift(1000);
  std::printf(
      "drift(1/120) / drift(1/1000): implicit %.2f, semi-implicit Euler %.2f (step ratio 8.33)\n",
      implicit_order, euler_order);
  EXPECT_GT(implicit_order, 4.0);
  EXPECT_LT(implicit_order, 12.0);
  EXPECT_GT(euler_order, 4.0);
  EXPECT_LT(euler_order, 12.0);
}

// The float path runs the same integrator: same bounds, and within 1e-3 of the scale of the
// double energy (measured 9.4e-5 at dt 1/120).
TEST(PhysicsSanity, UndampedChainEnergyDriftIsBoundedFloat) {
  const EnergyRecord coarse = chain_energy<float>(1.0 / 120.0, 10.0, true, kChainAmplitude);
  const EnergyRecord reference = chain_energy<double>(1.0 / 120.0, 10.0, true, kChainAmplitude);
  print_energy("float, implicit Coriolis, dt 1/120", coarse, 120);
  const double difference = max_difference(coarse, reference);
  std::printf("float vs double energy: max difference %.3e J (%.2e of the scale)\n", difference,
              difference / reference.scale);
  EXPECT_FALSE(coarse.flagged);
  EXPECT_LT(coarse.max_gain() / coarse.scale, 0.015);
  EXPECT_LT(coarse.max_loss() / coarse.scale, 0.25);
  EXPECT_LT(difference / reference.scale, 1e-3);
}

// The chaotic regime (full amplitude: the distal links whip round at up to 40 rad/s). With the
// default implicit Coriolis the chain stays finite and unflagged for 10 s at dt 1/120. Energy is
// not bounded tightly there: the linearly implicit step is not energy-stable for such motion and
// MuJoCo's mjINT_IMPLICIT gains as much (both about +160% at some instant); the two agree until
// chaos amplifies rounding (measured: to 1e-6 of the scale for the first 7 s).
TEST(PhysicsSanity, ChaoticChainStaysFiniteAndMatchesMuJoCoEarly) {
  const EnergyRecord ours = chain_energy<double>(1.0 / 120.0, 10.0, true);
  const EnergyRecord theirs = mujoco_chain_energy(1.0 / 120.0, 10.0, mjINT_IMPLICIT);
  print_energy("chaotic, implicit Coriolis, dt 1/120", ours, 120);
  print_energy("chaotic, MuJoCo implicit, dt 1/120", theirs, 120);
  EXPECT_FALSE(ours.flagged);
  ASSERT_EQ(ours.energy.size(), theirs.energy.size());
  double early = 0.0;
  for (int n = 0; n < 360; ++n)
    early = std::max(early, std::fabs(ours.energy[n] - theirs.energy[n]));
  std::printf("chaotic: max |E_ours - E_mujoco| over the first 3 s %.3e J\n", early);
  EXPECT_LT(early, 1e-6 * ours.scale);
}

// ---------------------------------------------------------------------------------------------
// Settling on the ground: once a body is at rest, its acceleration is zero, so the contact forces
// balance gravity exactly; with a horizontal floor the sum of the normal forces of the floor
// contacts equals the weight (friction is tangential). Read from
// StepWorkspace::contact_normal_force after step_block.

struct SettleResult {
  double weight = 0.0;             // N
  double worst_ratio_error = 0.0;  // max over the window of |floor normal force / weight - 1|
  double mean_ratio = 0.0;         // mean over the window of floor normal force / weight
  int min_floor_contacts = 0;      // over the window
  double max_speed = 0.0;          // largest |qvel| entry over the window
  double horizontal_travel = 0.0;  // m: how far the root moved in x-y over the window
  double root_height = 0.0;        // m: root z at the end
  bool flagged = false;
};

// Steps `settle_steps`, then measures over `window_steps` more. Every lane of the block starts
// from the same state; lane 0 is measured.
template <class L>
SettleResult settle(const Model& model, const StepConfig& config,
                    const std::vector<double>& qpos_start, int settle_steps, int window_steps) {
  using Real = RealOf<L>;
  Simulator<Real> sim(model, config);
  auto state = sim.make_state(lane_width<L>);
  for (int lane = 0; lane < state.stride; ++lane)
    for (int i = 0; i < sim.model().nq; ++i) state.q(i, lane) = static_cast<Real>(qpos_start[i]);
  StepWorkspace<L> ws(sim.model(), sim.layout(), config);
  auto step = [&]() {
    step_block<L>(sim.model(), sim.layout(), sim.collision_plan(), config, state, 0, ws);
  };
  for (int n = 0; n < settle_steps; ++n) step();
  SettleResult r;
  r.weight = sim.model().total_mass() * std::fabs(sim.model().gravity[2]);
  r.min_floor_contacts = std::numeric_limits<int>::max();
  const int lane = 0;
  const double x0 = state.q(0, lane), y0 = state.q(1, lane);
  for (int n = 0; n < window_steps; ++n) {
    step();
    double normal_force = 0.0;
    int floor_contacts = 0;
    for (int k = 0; k < ws.contacts.max_count; ++k) {
      const ContactSlot<L>& slot = ws.contacts.slots[k];
      if (lane_get(slot.active, lane) < 0.5) continue;
      if (lane_get(slot.body_a, lane) != 0.0 && lane_get(slot.body_b, lane) != 0.0)
        continue;  // self contact
      // The floor is horizontal: its normal is +-z, and the vertical component is what holds the
      // weight.
      normal_force +=
          lane_get(ws.contact_normal_force[k], lane) * std::fabs(lane_get(slot.normal.z, lane));
      floor_contacts += 1;
    }
    const double ratio = normal_force / r.weight;
    r.worst_ratio_error = std::max(r.worst_ratio_error, std::fabs(ratio - 1.0));
    r.mean_ratio += ratio / window_steps;
    r.min_floor_contacts = std::min(r.min_floor_contacts, floor_contacts);
    for (int i = 0; i < sim.model().nv; ++i)
      r.max_speed = std::max(r.max_speed, std::fabs(double(state.v(i, lane))));
  }
  r.horizontal_travel = std::hypot(state.q(0, lane) - x0, state.q(1, lane) - y0);
  r.root_height = state.q(2, lane);
  r.flagged = state.flagged[lane] != 0;
  return r;
}

void print_settle(const char* label, const SettleResult& r) {
  std::printf(
      "%s: weight %.3f N, floor force/weight mean %.6f, worst |ratio - 1| %.2e, >= %d floor "
      "contacts, "
      "max |qvel| %.2e, root travel %.2e m, root z %.4f m\n",
      label, r.weight, r.mean_ratio, r.worst_ratio_error, r.min_floor_contacts, r.max_speed,
      r.horizontal_travel, r.root_height);
}

const char* kBoxXml = R"(
<mujoco model="box on floor">
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <body name="box" pos="0 0 0.2">
      <freejoint name="root"/>
      <geom name="box" type="box" size="0.2 0.15 0.1" density="800"/>
    </body>
  </worldbody>
</mujoco>)";

// A 0.4 x 0.3 x 0.2 m box (19.2 kg) dropped from 10 cm with a 0.1 rad tilt, so that it lands on
// an edge, bounces and rocks before coming to rest on its face.
template <class L>
SettleResult box_settles() {
  const Model model = load_mjcf_string(kBoxXml, "box.xml");
  std::vector<double> qpos = model.qpos0;
  const double tilt = 0.1;
  qpos[3] = std::cos(tilt / 2);
  qpos[4] = std::sin(tilt / 2);
  return settle<L>(model, StepConfig{}, qpos, 240, 120);  // 2 s to settle, 1 s measured
}

TEST(PhysicsSanity, BoxDroppedOnFloorSettlesNormalForceEqualsWeight) {
  const SettleResult d = box_settles<double>();
  const SettleResult f = box_settles<FloatPack>();
  print_settle("box, double", d);
  print_settle("box, float", f);
  for (const SettleResult& r : {d, f}) {
    EXPECT_FALSE(r.flagged);
    EXPECT_GE(r.min_floor_contacts, 4);  // resting on a face
    EXPECT_NEAR(r.root_height, 0.1, 1e-3);
    EXPECT_LT(r.worst_ratio_error, 0.01);
  }
}

// A body at rest on a flat floor with no tangential load must stay put: static friction holds it.
// Soft contacts let it sink slightly (the regularised constraint), never slide. Bound: under
// 1 mm of travel over 10 s and |qvel| under 1e-3 (m/s, rad/s).
// History: before the contact warm start (commit ea0c24d) this failed. With 16 projected
// Gauss-Seidel sweeps started from zero, the unconverged normal impulses of the four corner
// contacts (a rank-deficient, regularised system) left a tangential bias that the friction rows
// balanced only at a nonzero slip: the box crept at 4.9e-4 m/s and spun at 1.2e-3 rad/s (with 100
// sweeps, 2e-7 m/s; MuJoCo 2.2.2's PGS at 16 iterations creeps too, its Newton solver does not).
// Measured with the warm start: 7.7e-13 m over 10 s.
TEST(PhysicsSanity, BoxAtRestOnFloorDoesNotCreep) {
  const Model model = load_mjcf_string(kBoxXml, "box.xml");
  std::vector<double> qpos = model.qpos0;
  const double tilt = 0.1;
  qpos[3] = std::cos(tilt / 2);
  qpos[4] = std::sin(tilt / 2);
  const SettleResult r = settle<double>(model, StepConfig{}, qpos, 240, 1200);
  print_settle("box at rest, 10 s window", r);
  EXPECT_LT(r.horizontal_travel, 1e-3);
  EXPECT_LT(r.max_speed, 1e-3);
}

// The SMPL humanoid dropped from 2 cm with PD (the model's PHC gains) holding the rest pose. It
// does not stay upright: PD on the joints alone, with no balance control, cannot keep the centre
// of mass over the feet, so it tips over after about 1.5 s and comes to rest lying on the floor
// (pelvis at about 0.1 m). Lying there it is a settled multi-contact body, which is what the
// force balance needs; the check runs over 2 s once it has lain still for 6 s.
template <class L>
SettleResult humanoid_settles() {
  const Model model = load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml");
  std::vector<double> qpos = model.qpos0;
  qpos[2] += 0.02;
  return settle<L>(model, StepConfig{}, qpos, 960, 240);
}

TEST(PhysicsSanity, HumanoidDroppedOnFloorSettlesNormalForceEqualsWeight) {
  const SettleResult d = humanoid_settles<double>();
  const SettleResult f = humanoid_settles<FloatPack>();
  print_settle("humanoid, double", d);
  print_settle("humanoid, float", f);
  for (const SettleResult& r : {d, f}) {
    EXPECT_FALSE(r.flagged);
    EXPECT_GE(r.min_floor_contacts, 3);
    EXPECT_LT(r.worst_ratio_error, 0.01);
    EXPECT_NEAR(r.mean_ratio, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace mpyr::engine
