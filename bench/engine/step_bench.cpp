// Per-block cost of one physics step: the whole step_block in float (one FloatPack block of
// 16 envs) and double (one env), with contacts on and off, and each stage alone on a snapshot of a
// humanoid after 2 s of the random-target scenario. items_processed counts env-steps, so float and
// double rates compare directly. Whole-batch and MuJoCo figures come from `mpyr bench physics`.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/bias_derivative.hpp"
#include "engine/bias_forces.hpp"
#include "engine/collision.hpp"
#include "engine/contact_solver.hpp"
#include "engine/factorization.hpp"
#include "engine/integration.hpp"
#include "engine/joint_forces.hpp"
#include "engine/kinematics.hpp"
#include "engine/mass_matrix.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

// engine_bench has no compile-time source directory; the benchmark source sits two levels below
// the repository root, and MPYR_MODEL overrides for installed or moved trees.
std::string model_path() {
  if (const char* path = std::getenv("MPYR_MODEL")) return path;
  return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "assets" / "smpl_humanoid.xml").string();
}

constexpr int kWarmupSteps = 240;  // 2 s at 1/120: feet on the ground, limbs moving

// One lane block on the scenario, warmed up, with a workspace filled by one last step so that
// every stage's inputs (kinematics, contacts, mass matrix, ...) are realistic.
template <class L>
struct Block {
  using Real = RealOf<L>;
  Simulator<Real> sim;
  BatchState<Real> state;
  PdScenario scenario;
  StepWorkspace<L> ws;

  explicit Block(bool contacts)
      : sim(load_mjcf(model_path()), config(contacts)), state(sim.make_state(lane_width<L>)),
        ws(sim.model(), sim.layout(), sim.config()) {
    for (int s = 0; s < kWarmupSteps; ++s) step();
  }
  static StepConfig config(bool contacts) {
    StepConfig c;
    c.contacts = contacts;
    return c;
  }
  void step() {
    update_pd_targets(sim.model(), scenario, state);
    step_block<L>(sim.model(), sim.layout(), sim.collision_plan(), sim.config(), state, 0, ws);
  }
  int flagged() const {
    int n = 0;
    for (int e = 0; e < state.num_envs; ++e) n += state.flagged[e];
    return n;
  }
};

template <class L>
void report(benchmark::State& bench, const Block<L>& block) {
  bench.SetItemsProcessed(static_cast<int64_t>(bench.iterations()) * lane_width<L>);
  bench.counters["lanes"] = lane_width<L>;
  bench.counters["flagged"] = block.flagged();
  bench.counters["contacts_max"] = block.ws.contacts.max_count;  // solver loops run to this bound
}

// The whole pipeline, including the scenario's target update (a few percent: it is scalar).
template <class L>
void BM_StepBlock(benchmark::State& bench) {
  Block<L> block(bench.range(0) != 0);
  for (auto _ : bench) {
    block.step();
    benchmark::ClobberMemory();
  }
  report(bench, block);
}
BENCHMARK(BM_StepBlock<FloatPack>)->ArgName("contacts")->Arg(1)->Arg(0);
BENCHMARK(BM_StepBlock<double>)->ArgName("contacts")->Arg(1)->Arg(0);

// ---- stages alone, on the snapshot left by the warm-up; in-place stages restore their input ----

template <class L>
void BM_StageKinematics(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  const Model& model = block.sim.model();
  for (auto _ : bench) {
    forward_kinematics(model, block.sim.layout(), ws.qpos.data(), ws.kin);
    body_velocities(model, ws.kin, ws.qvel.data(), ws.vel);
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

template <class L>
void BM_StageCollision(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  for (auto _ : bench) {
    geom_poses(block.sim.model(), ws.kin, ws.geoms);
    detect_contacts(block.sim.model(), block.sim.collision_plan(), ws.geoms, ws.contacts);
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

template <class L>
void BM_StageMassMatrix(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  std::vector<L> matrix(ws.mass_matrix.size());
  for (auto _ : bench) {
    mass_matrix(block.sim.model(), block.sim.layout(), ws.kin, ws.composite.data(), matrix.data());
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

template <class L>
void BM_StageBiasForces(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  for (auto _ : bench) {
    bias_forces(block.sim.model(), ws.kin, ws.vel, ws.qvel.data(), ws.body_force.data(), ws.bias.data());
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

// Joint forces, LDL^T factorisation and one solve: they work in place on M, so M is rebuilt from
// a saved copy each iteration (a copy of nnz lanes, small next to the factorisation).
template <class L>
void BM_StageJointForcesAndFactor(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  const Model& model = block.sim.model();
  std::vector<L> unfactored(ws.mass_matrix.size());
  mass_matrix(model, block.sim.layout(), ws.kin, ws.composite.data(), unfactored.data());
  std::vector<L> force0(ws.bias.size());  // applied forces are zero in the scenario
  for (size_t i = 0; i < force0.size(); ++i) force0[i] = -ws.bias[i];
  for (auto _ : bench) {
    ws.mass_matrix = unfactored;
    ws.force = force0;
    joint_forces(model, block.sim.layout(), block.sim.config(), ws.qpos.data(), ws.qvel.data(), ws.target.data(),
                 ws.force.data(), ws.mass_matrix.data());
    factorize_ldl(block.sim.layout(), ws.mass_matrix.data());
    ws.qacc = ws.force;
    solve_ldl(block.sim.layout(), ws.mass_matrix.data(), ws.qacc.data());
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

// The contact solve on the snapshot's factor and unconstrained accelerations. The workspace after
// step_block holds the constrained qacc, so the unconstrained one is recomputed once up front.
template <class L>
void BM_StageContactSolve(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  std::vector<L> unconstrained = ws.force;
  solve_ldl(block.sim.layout(), ws.mass_matrix.data(), unconstrained.data());
  for (auto _ : bench) {
    solve_contacts(block.sim.model(), block.sim.layout(), block.sim.config(), ws.kin, ws.contacts,
                   ws.mass_matrix.data(), ws.qvel.data(), unconstrained.data(), ws.constraint_force.data(),
                   ws.contact_normal_force.data(), ws.contact_scratch);
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

// The implicit Coriolis path: M + h dC/dv assembled, LU-factorised and solved with the total force.
template <class L>
void BM_StageImplicitCoriolis(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  const Model& model = block.sim.model();
  const TreeLayout& layout = block.sim.layout();
  std::vector<L> augmented(ws.mass_matrix.size());
  mass_matrix(model, layout, ws.kin, ws.composite.data(), augmented.data());
  std::vector<L> force(ws.bias.size());
  for (size_t i = 0; i < force.size(); ++i) force[i] = -ws.bias[i];
  joint_forces(model, layout, block.sim.config(), ws.qpos.data(), ws.qvel.data(), ws.target.data(), force.data(),
               augmented.data());
  for (auto _ : bench) {
    ws.implicit_lower = augmented;
    ws.implicit_upper = augmented;
    add_bias_velocity_derivative(model, layout, ws.kin, ws.vel, ws.qvel.data(), block.sim.config().timestep,
                                 ws.implicit_lower.data(), ws.implicit_upper.data(), ws.bias_derivative);
    factorize_lu(layout, ws.implicit_lower.data(), ws.implicit_upper.data());
    ws.qacc = force;
    solve_lu(layout, ws.implicit_lower.data(), ws.implicit_upper.data(), ws.qacc.data());
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

template <class L>
void BM_StageIntegrate(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  for (auto _ : bench) {
    ws.next_qpos = ws.qpos;
    ws.next_qvel = ws.qvel;
    integrate(block.sim.model(), block.sim.config().timestep, ws.qacc.data(), ws.next_qpos.data(),
              ws.next_qvel.data());
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

#define MPYR_STAGE_BENCH(name)        \
  BENCHMARK(name<FloatPack>);         \
  BENCHMARK(name<double>)
MPYR_STAGE_BENCH(BM_StageKinematics);
MPYR_STAGE_BENCH(BM_StageCollision);
MPYR_STAGE_BENCH(BM_StageMassMatrix);
MPYR_STAGE_BENCH(BM_StageBiasForces);
MPYR_STAGE_BENCH(BM_StageJointForcesAndFactor);
MPYR_STAGE_BENCH(BM_StageContactSolve);
MPYR_STAGE_BENCH(BM_StageImplicitCoriolis);
MPYR_STAGE_BENCH(BM_StageIntegrate);

}  // namespace
}  // namespace mpyr::engine
