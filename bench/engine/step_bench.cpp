// Per-block cost of one physics step: the whole step_block in float (one FloatPack block of
// 16 envs) and double (one env), with contacts on and off, each stage alone on a snapshot of a
// humanoid after 2 s of the random-target scenario, and the hand count of floating-point operations
// per env-step (BM_FlopCensus). items_processed counts env-steps, so float and double rates compare
// directly. Whole-batch and MuJoCo figures come from `mpyr bench physics`; see docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <ctime>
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
  return (std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "assets" /
          "smpl_humanoid.xml")
      .string();
}

constexpr int kWarmupSteps = 240;  // 2 s at 1/120: feet on the ground, limbs moving

// ---- hand count of floating-point operations ----
//
// Each constant below is read off the code it names (engine/lane_math.hpp, spatial.hpp, the stage
// files, collision_primitives.hpp): one add, subtract, multiply, divide or square root is one
// flop, so a fused multiply-add is two; compares, selects, abs, min/max and integer work are not
// counted, and sin/cos are counted apart as calls. The stage functions below walk the same loop
// nests as the engine over the model's tables and the block's actual contact slots, so the count
// follows the topology and contact state exactly; the per-iteration constants must be kept in
// step with the engine when its arithmetic changes (they describe the tree at the commit noted in
// docs/performance.md). A lane block executes every operation for all of its lanes, so the count
// is per lane, i.e. per env-step, including rows of contact slots a lane does not use.
namespace flops {
constexpr double kVecAdd = 3, kScaleVec = 3, kDot = 5, kCross = 9, kMatVec = 15, kMatMat = 45;
constexpr double kRotate = 30;  // rotate(): cross, 2*, w*t, cross, two adds
constexpr double kQuatMul = 28, kNormalizeQuat = 13, kToMatrix = 30;
constexpr double kRotateInertia = 90;   // R A R^T, two 3x3 products
constexpr double kSpatialInertia = 29;  // parallel-axis shift
constexpr double kInertiaTimesMotion = 42, kInertiaAdd = 10;
constexpr double kMotionAdd = 6, kScaleMotion = 6, kCrossMotion = 30, kCrossForce = 30,
                 kForceAdd = 6;
constexpr double kMotionDotForce = 11;
constexpr double kIntegrateQuaternion = 56;  // plus one sin and one cos

// Collision kernels (collision_primitives.hpp) per call, and the candidates each returns.
double kernel_flops(PairKernel kernel) {
  switch (kernel) {
    case PairKernel::PlaneSphere:
      return 21;
    case PairKernel::PlaneCapsule:
      return 51;
    case PairKernel::PlaneBox:
      return 114;
    case PairKernel::SphereSphere:
      return 37;
    case PairKernel::SphereCapsule:
      return 70;
    case PairKernel::CapsuleCapsule:
      return 126;
    case PairKernel::Fcl:
      return 0;  // scalar double library code, counted as calls instead
  }
  return 0;
}
int kernel_candidates(PairKernel kernel) {
  return kernel == PairKernel::PlaneCapsule ? 2 : kernel == PairKernel::PlaneBox ? 4 : 1;
}

struct Count {
  double kinematics = 0, collision = 0, mass_matrix = 0, bias_forces = 0, joint_forces = 0,
         implicit_coriolis = 0, factor_solve = 0, contacts = 0, integrate = 0;
  double transcendental = 0;  // sin/cos calls per env-step
  double fcl_calls = 0;       // per env-step (lanes in reach of an FCL pair)
  double contact_slots = 0;   // slots the solver loops over (the block's largest count)
  double contact_slots_squared = 0;
  double contact_rows = 0;
  double slot_dofs = 0;        // sum over slots of |D_k|, the dofs the slot's rows touch
  double slot_path_terms = 0;  // sum over slots of P_k = sum over D_k of 2 (depth - 1)
  double total() const {
    return kinematics + collision + mass_matrix + bias_forces + joint_forces + implicit_coriolis +
           factor_solve + contacts + integrate;
  }
  Count& operator+=(const Count& o) {
    kinematics += o.kinematics;
    collision += o.collision;
    mass_matrix += o.mass_matrix;
    bias_forces += o.bias_forces;
    joint_forces += o.joint_forces;
    implicit_coriolis += o.implicit_coriolis;
    factor_solve += o.factor_solve;
    contacts += o.contacts;
    integrate += o.integrate;
    transcendental += o.transcendental;
    fcl_calls += o.fcl_calls;
    contact_slots += o.contact_slots;
    contact_slots_squared += o.contact_slots_squared;
    contact_rows += o.contact_rows;
    slot_dofs += o.slot_dofs;
    slot_path_terms += o.slot_path_terms;
    return *this;
  }
};

// forward_kinematics + body_velocities (kinematics.cpp).
void count_kinematics(const Model& m, Count& n) {
  double f = 0;
  for (int b = 1; b < m.nbody(); ++b) {
    f +=
        kVecAdd + kRotate + kQuatMul + kNormalizeQuat;  // parent pose composed, final normalisation
    for (int j = m.body_joint_start[b]; j < m.body_joint_start[b] + m.body_joint_count[b]; ++j) {
      switch (m.joint_type[j]) {
        case JointType::Free:
          f += kNormalizeQuat;
          break;
        case JointType::Hinge:
          // anchor, world axis, axis_angle (q - q0, half angle, 3 products), compose, re-anchor
          f += (kRotate + kVecAdd) + kRotate + 5 + kQuatMul + (kRotate + kVecAdd);
          n.transcendental += 2;
          break;
        case JointType::Ball:
          f += (kRotate + kVecAdd) + kNormalizeQuat + kQuatMul + (kRotate + kVecAdd);
          break;
      }
    }
  }
  // rotation matrix, com, world inertia, spatial inertia about the tree's reference point
  f += m.nbody() * (kToMatrix + kMatVec + kVecAdd + kRotateInertia + kVecAdd + kSpatialInertia);
  for (int d = 0; d < m.nv; ++d) {
    const int j = m.dof_joint[d];
    const bool translation = m.joint_type[j] == JointType::Free && d - m.joint_dof_adr[j] < 3;
    if (!translation) f += kVecAdd + kCross;  // axis x (c - anchor)
  }
  // body_velocities
  for (int b = 1; b < m.nbody(); ++b) {
    for (int d = m.body_dof_start[b]; d < m.body_dof_start[b] + m.body_dof_count[b]; ++d) {
      const int j = m.dof_joint[d];
      const int k = d - m.joint_dof_adr[j];
      const JointType type = m.joint_type[j];
      if (type == JointType::Free && k < 3) {
        if (k == 2) f += 3 * (kScaleMotion + kMotionAdd);
        continue;
      }
      f += kCrossMotion;
      if (type == JointType::Hinge) {
        f += kScaleMotion + kMotionAdd;
      } else {
        const int first_rot = m.joint_dof_adr[j] + (type == JointType::Free ? 3 : 0);
        if (d == first_rot + 2) f += 3 * (kScaleMotion + kMotionAdd);
      }
    }
  }
  n.kinematics += f;
}

// mass_matrix.cpp (CRBA) and bias_forces.cpp (RNE), plus force = applied - bias in step.cpp.
void count_dynamics(const Model& m, const TreeLayout& t, Count& n) {
  double crba = 0;
  for (int b = m.nbody() - 1; b > 0; --b)
    if (m.body_parent[b] > 0) crba += kInertiaAdd;
  for (int i = 0; i < m.nv; ++i)
    crba += kInertiaTimesMotion + t.row_length[i] * kMotionDotForce + 1;
  n.mass_matrix += crba;
  double rne = 0;
  for (int b = 1; b < m.nbody(); ++b) {
    rne += m.body_dof_count[b] * (kScaleMotion + kMotionAdd);
    rne += 2 * kInertiaTimesMotion + kCrossForce + kForceAdd;
    if (m.body_parent[b] > 0) rne += kForceAdd;
  }
  rne += m.nv * kMotionDotForce + m.nv;
  n.bias_forces += rne;
}

// joint_forces.cpp: implicit PD with the torque-limit gain scaling, passive spring-dampers, limits.
void count_joint_forces(const Model& m, const StepConfig& c, Count& n) {
  double f = 0;
  for (int a = 0; a < m.nu(); ++a) {
    const int j = m.actuator_joint[a];
    if (m.joint_type[j] != JointType::Hinge || (m.joint_kp[j] == 0 && m.joint_kd[j] == 0)) continue;
    f += 6 + 4 + 4;                               // tau, h d + h^2 k, force and diagonal updates
    if (m.joint_torque_limit[j] > 0) f += 3 + 1;  // predicted end-of-step torque, scale
  }
  for (int j = 0; j < m.njoint(); ++j) {
    if (m.joint_type[j] != JointType::Hinge) continue;
    const int d = m.joint_dof_adr[j];
    const double ks = m.joint_stiffness.empty() ? 0.0 : m.joint_stiffness[j];
    if (ks != 0 || m.dof_damping[d] != 0) f += 12;
    if (c.joint_limits && m.joint_limited[j]) f += 15;
  }
  n.joint_forces += f;
}

double count_factorize_ldl(const TreeLayout& t) {
  double f = 0;
  for (int k = 0; k < t.nv; ++k) {
    f += 1;
    for (int p = 1; p < t.row_length[k]; ++p) f += 1 + 2.0 * (t.row_length[k] - p);
  }
  return f;
}
double count_triangular_solves(const TreeLayout& t) {  // solve_ldl and solve_lu alike
  double f = t.nv;
  for (int k = 0; k < t.nv; ++k) f += 4.0 * (t.row_length[k] - 1);
  return f;
}
double count_factorize_lu(const TreeLayout& t) {
  double f = 0;
  for (int k = 0; k < t.nv; ++k) {
    f += 1;
    for (int p = 1; p < t.row_length[k]; ++p) {
      const int len_a = t.row_length[k] - p;
      f += 2 + 2.0 * len_a + 2.0 * (len_a - 1);
    }
  }
  return f;
}

// Mirrors feeds_axis_rate in bias_derivative.cpp.
bool feeds_axis_rate(const Model& m, int j, int d) {
  const int joint_j = m.dof_joint[j], joint_d = m.dof_joint[d];
  const JointType type_d = m.joint_type[joint_d];
  if (type_d == JointType::Free && d - m.joint_dof_adr[joint_d] < 3) return false;
  if (joint_j == joint_d && type_d != JointType::Hinge) {
    const bool j_rotational = type_d == JointType::Ball || j - m.joint_dof_adr[joint_j] >= 3;
    if (j_rotational) return false;
  }
  return true;
}

// bias_derivative.cpp's recursive path (the one the humanoid takes): per-body K, p and momentum,
// their subtree sums, per-dof psi, Ic S, B^T S and Ic psi + B S, then two dots per stored lower entry
// and one per upper; then (M + h D) = LU and one solve.
void count_implicit_coriolis(const Model& m, const TreeLayout& t, Count& n) {
  // J [w]x 27, 2 h.u 6, K11 diagonal 12 and off-diagonal 15, p 15, momentum I v
  double f = (m.nbody() - 1) * (27 + 6 + 12 + 15 + 15 + kInertiaTimesMotion);
  for (int b = 1; b < m.nbody(); ++b)
    if (m.body_parent[b] > 0) f += 6 + 3 + kForceAdd;  // subtree sums
  for (int j = 0; j < m.nv; ++j) {
    const int bj = m.dof_body[j];
    for (int d = j + 1; d < m.body_dof_start[bj] + m.body_dof_count[bj]; ++d)
      if (feeds_axis_rate(m, j, d)) f += kCrossMotion + kScaleMotion + kMotionAdd;
    // S x v and psi 36, K11 a 15, a x tau 9, B S 30, B^T S 30, Ic S, Ic psi + B S
    f += kCrossMotion + 6 + 15 + kCross + 30 + 30 + 2 * kInertiaTimesMotion + kForceAdd;
    f += 2 * kMotionDotForce + 3;                              // diagonal
    f += (t.row_length[j] - 1) * (3 * kMotionDotForce + 5);  // lower and upper entries of row j
  }
  f += m.nv;  // qacc = force + J^T lambda
  f += count_factorize_lu(t) + count_triangular_solves(t);
  n.implicit_coriolis += f;
}

// contact_solver.cpp on the block's actual slots: per slot the dofs that move its bodies in any
// active lane (the solver's slot_dofs), rows = 3 per slot up to the block's largest count.
template <class L>
void count_contacts(const Model& m, const TreeLayout& t, const StepConfig& c,
                    const ContactSet<L>& set, Count& n) {
  const int nc = set.max_count, rows = 3 * nc, nv = m.nv;
  n.contact_slots += nc;
  n.contact_slots_squared += static_cast<double>(nc) * nc;
  n.contact_rows += rows;
  if (nc == 0) return;
  std::vector<std::vector<int>> dofs(nc);
  double f = 0;
  for (int k = 0; k < nc; ++k) {
    const ContactSlot<L>& slot = set.slots[k];
    std::vector<std::uint32_t> bits(t.dof_words, 0u);
    for (int lane = 0; lane < lane_width<L>; ++lane) {
      if (lane_get(slot.active, lane) < 0.5f) continue;
      const int a = static_cast<int>(lane_get(slot.body_a, lane)),
                b = static_cast<int>(lane_get(slot.body_b, lane));
      for (int w = 0; w < t.dof_words; ++w)
        bits[w] |= t.body_dof_bits[static_cast<size_t>(a) * t.dof_words + w] |
                   t.body_dof_bits[static_cast<size_t>(b) * t.dof_words + w];
    }
    int roots = 0, current_root = -1;
    for (int j = 0; j < nv; ++j) {
      if (!((bits[j / 32] >> (j % 32)) & 1u)) continue;
      dofs[k].push_back(j);
      const int root = t.body_root[m.dof_body[j]];
      if (root != current_root) {
        current_root = root;
        ++roots;
      }
    }
    const double nd = static_cast<double>(dofs[k].size());
    n.slot_dofs += nd;
    for (int j : dofs[k]) n.slot_path_terms += 2.0 * (t.row_length[j] - 1);
    // moves * active, tangent frame, lever-arm crosses per tree, 3 Jacobian rows per dof
    f += nv + 28 + 30.0 * roots + 37 * nd;
  }
  f += 2.0 * nv;  // D^-1/2
  for (int r = 0; r < rows; ++r) {
    const std::vector<int>& d = dofs[r / 3];
    for (int k : d) f += 2.0 * (t.row_length[k] - 1);  // W^T = D^-1/2 L^-T J^T, on the slot's dofs
    f += static_cast<double>(d.size());
    f += (r + 1) * 2.0 * static_cast<double>(d.size());  // Delassus W W^T, lower triangle
    f +=
        4.0 * static_cast<double>(d.size()) + 6 + (r % 3 == 0 ? 3 : 0);  // rhs, regulariser, 1/A_ii
    f += 2.0 * static_cast<double>(d.size());                            // J^T lambda
  }
  // PGS sweeps: per row the residual in four partial sums (2 rows + 2 + 3) and the update (2); per
  // slot the cone projection. Warm starting only selects, so it adds no flops.
  f += c.solver_iterations * (rows * (2.0 * rows + 7) + 8.0 * nc);
  n.contacts += f;
}

// collision.cpp: geom poses, reach tests over the plan, analytic kernels for pairs any lane
// reaches (the whole pair is skipped otherwise), and the insertion arithmetic per candidate.
template <class L>
void count_collision(const Model& m, const CollisionPlan& plan, const GeomPoses<L>& poses,
                     Count& n) {
  double f = m.ngeom() * (kMatVec + kVecAdd + kToMatrix + kMatMat);
  for (const CollisionPair& pair : plan.pairs) {
    const bool plane = m.geom_type[pair.geom_a] == GeomType::Plane;
    f += plane ? kVecAdd + kDot : kVecAdd + kDot + 1;
    int lanes_in_reach = 0;
    for (int lane = 0; lane < lane_width<L>; ++lane) {
      const Vec3<L>& pb = poses.position[pair.geom_b];
      const Vec3<L>& pa = poses.position[pair.geom_a];
      const double dx = lane_get(pb.x, lane) - lane_get(pa.x, lane),
                   dy = lane_get(pb.y, lane) - lane_get(pa.y, lane),
                   dz = lane_get(pb.z, lane) - lane_get(pa.z, lane);
      bool reach;
      if (plane) {
        const Mat3<L>& r = poses.rotation[pair.geom_a];
        const double height =
            dx * lane_get(r.m[2], lane) + dy * lane_get(r.m[5], lane) + dz * lane_get(r.m[8], lane);
        reach = height < plan.geom_bounding_radius[pair.geom_b] + pair.margin;
      } else {
        reach = dx * dx + dy * dy + dz * dz < pair.reach * pair.reach;
      }
      lanes_in_reach += reach;
    }
    if (lanes_in_reach == 0) continue;
    if (pair.kernel == PairKernel::Fcl) {
      n.fcl_calls += static_cast<double>(lanes_in_reach) / lane_width<L>;
      continue;
    }
    f += kernel_flops(pair.kernel) + 3.0 * kernel_candidates(pair.kernel);
  }
  n.collision += f;
}

// integration.cpp and the finiteness check of step.cpp (x - x per coordinate).
void count_integrate(const Model& m, Count& n) {
  double f = 2.0 * m.nv;
  for (int j = 0; j < m.njoint(); ++j) {
    switch (m.joint_type[j]) {
      case JointType::Free:
        f += 6 + kIntegrateQuaternion;
        n.transcendental += 2;
        break;
      case JointType::Ball:
        f += kIntegrateQuaternion;
        n.transcendental += 2;
        break;
      case JointType::Hinge:
        f += 2;
        break;
    }
  }
  n.integrate += f + m.nq + m.nv;
}

// Operations per env-step of the block step_block just advanced (its workspace holds the contacts).
template <class L>
Count count_step(const Model& m, const TreeLayout& t, const CollisionPlan& plan,
                 const StepConfig& c, const StepWorkspace<L>& ws) {
  Count n;
  count_kinematics(m, n);
  if (c.contacts) count_collision(m, plan, ws.geoms, n);
  count_dynamics(m, t, n);
  count_joint_forces(m, c, n);
  n.factor_solve += count_factorize_ldl(t) + count_triangular_solves(t);
  count_contacts(m, t, c, ws.contacts, n);
  if (c.implicit_coriolis) {
    count_implicit_coriolis(m, t, n);
  } else if (ws.contacts.max_count > 0) {
    n.factor_solve += count_triangular_solves(t) + m.nv;
  }
  count_integrate(m, n);
  return n;
}
}  // namespace flops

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
      : sim(load_mjcf(model_path()), config(contacts)),
        state(sim.make_state(lane_width<L>)),
        ws(sim.model(), sim.layout(), sim.config()) {
    for (int s = 0; s < kWarmupSteps; ++s) step();
  }
  static StepConfig config(bool contacts) {
    StepConfig c;
    c.contacts = contacts;
    return c;
  }
  // Flagged lanes are reset, as training would: with contacts off the humanoid free-falls past
  // the speed bound within seconds, and a frozen lane would no longer exercise the stages.
  void step() {
    update_pd_targets(sim.model(), scenario, state);
    step_block<L>(sim.model(), sim.layout(), sim.collision_plan(), sim.config(), state, 0, ws);
    for (int e = 0; e < state.num_envs; ++e) {
      if (!state.flagged[e]) continue;
      sim.reset(state, {e});
      ++resets;
    }
  }
  long resets = 0;
};

template <class L>
void report(benchmark::State& bench, const Block<L>& block) {
  bench.SetItemsProcessed(static_cast<int64_t>(bench.iterations()) * lane_width<L>);
  bench.counters["lanes"] = lane_width<L>;
  bench.counters["resets"] = static_cast<double>(block.resets);  // lanes flagged (then reset)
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
  // Hand-counted flops averaged over further (untimed) steps of the same block; the rate uses the
  // benchmark's CPU time per env-step.
  constexpr int kCountSteps = 32;
  flops::Count count;
  for (int s = 0; s < kCountSteps; ++s) {
    block.step();
    count += flops::count_step(block.sim.model(), block.sim.layout(), block.sim.collision_plan(),
                               block.sim.config(), block.ws);
  }
  const double per_step = count.total() / kCountSteps;
  bench.counters["flops_per_env_step"] = per_step;
  bench.counters["FLOPS"] =
      benchmark::Counter(per_step * static_cast<double>(bench.iterations()) * lane_width<L>,
                         benchmark::Counter::kIsRate);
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
    detect_contacts(block.sim.model(), block.sim.collision_plan(), ws.geoms, block.sim.config().max_contacts,
                    ws.contacts);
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
    bias_forces(block.sim.model(), ws.kin, ws.vel, ws.qvel.data(), ws.body_force.data(),
                ws.bias.data());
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
    joint_forces(model, block.sim.layout(), block.sim.config(), ws.qpos.data(), ws.qvel.data(),
                 ws.target.data(), ws.force.data(), ws.mass_matrix.data());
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
                   ws.mass_matrix.data(), ws.qvel.data(), unconstrained.data(), ws.warm_slots, ws.warm_id.data(),
                   ws.warm_impulse.data(), ws.constraint_force.data(), ws.solved_impulse.data(),
                   ws.contact_normal_force.data(), ws.contact_scratch);
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

// The implicit Coriolis path: M + h dC/dv assembled, LU-factorised and solved with the total force.
// `Columns` runs the column-by-column derivative (the peer of the recursive one).
enum class CoriolisPath { Recursive, Columns };

template <class L, CoriolisPath Path>
void stage_implicit_coriolis(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  const Model& model = block.sim.model();
  const TreeLayout& layout = block.sim.layout();
  std::vector<L> augmented(ws.mass_matrix.size());
  mass_matrix(model, layout, ws.kin, ws.composite.data(), augmented.data());
  std::vector<L> force(ws.bias.size());
  for (size_t i = 0; i < force.size(); ++i) force[i] = -ws.bias[i];
  joint_forces(model, layout, block.sim.config(), ws.qpos.data(), ws.qvel.data(), ws.target.data(),
               force.data(), augmented.data());
  const double h = block.sim.config().timestep;
  for (auto _ : bench) {
    ws.implicit_lower = augmented;
    ws.implicit_upper = augmented;
    if constexpr (Path == CoriolisPath::Recursive)
      add_bias_velocity_derivative(model, layout, ws.kin, ws.vel, ws.composite.data(), ws.qvel.data(), h,
                                   ws.implicit_lower.data(), ws.implicit_upper.data(), ws.bias_derivative);
    else
      add_bias_velocity_derivative_by_columns(model, layout, ws.kin, ws.vel, ws.qvel.data(), h,
                                              ws.implicit_lower.data(), ws.implicit_upper.data(),
                                              ws.bias_derivative);
    factorize_lu(layout, ws.implicit_lower.data(), ws.implicit_upper.data());
    ws.qacc = force;
    solve_lu(layout, ws.implicit_lower.data(), ws.implicit_upper.data(), ws.qacc.data());
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

// The derivative alone (no LU), recursive and by columns.
template <class L, CoriolisPath Path>
void stage_coriolis_derivative(benchmark::State& bench) {
  Block<L> block(true);
  auto& ws = block.ws;
  const Model& model = block.sim.model();
  const TreeLayout& layout = block.sim.layout();
  const double h = block.sim.config().timestep;
  for (auto _ : bench) {
    if constexpr (Path == CoriolisPath::Recursive)
      add_bias_velocity_derivative(model, layout, ws.kin, ws.vel, ws.composite.data(), ws.qvel.data(), h,
                                   ws.implicit_lower.data(), ws.implicit_upper.data(), ws.bias_derivative);
    else
      add_bias_velocity_derivative_by_columns(model, layout, ws.kin, ws.vel, ws.qvel.data(), h,
                                              ws.implicit_lower.data(), ws.implicit_upper.data(),
                                              ws.bias_derivative);
    benchmark::ClobberMemory();
  }
  report(bench, block);
}

template <class L>
void BM_StageImplicitCoriolis(benchmark::State& bench) {
  stage_implicit_coriolis<L, CoriolisPath::Recursive>(bench);
}
template <class L>
void BM_StageImplicitCoriolisByColumns(benchmark::State& bench) {
  stage_implicit_coriolis<L, CoriolisPath::Columns>(bench);
}
template <class L>
void BM_StageCoriolisDerivative(benchmark::State& bench) {
  stage_coriolis_derivative<L, CoriolisPath::Recursive>(bench);
}
template <class L>
void BM_StageCoriolisDerivativeByColumns(benchmark::State& bench) {
  stage_coriolis_derivative<L, CoriolisPath::Columns>(bench);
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

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Steps a 1024-env batch (64 float blocks) through 2 s of the scenario from rest twice: once timed
// (thread CPU time, so other load on a shared machine does not count), once block by block with
// the hand count. Replay is deterministic, so both passes do exactly the same work, and
// FLOPS = counted operations / timed seconds. Reports the count per env-step by stage with the
// contact statistics it depends on. One iteration; the benchmark's own time covers both passes.
void BM_FlopCensus(benchmark::State& bench) {
  constexpr int kEnvs = 1024, kSteps = 240;
  using L = FloatPack;
  Simulator<float> sim(load_mjcf(model_path()), StepConfig{});
  PdScenario scenario;
  StepWorkspace<L> ws(sim.model(), sim.layout(), sim.config());
  flops::Count count;
  double lane_contacts = 0, block_steps = 0, timed_cpu = 0;
  std::uint64_t timed_hash = 0;
  BatchState<float> state;
  for (auto _ : bench) {
    {
      auto timed = sim.make_state(kEnvs);
      const double start = thread_cpu_seconds();
      for (int s = 0; s < kSteps; ++s) {
        update_pd_targets(sim.model(), scenario, timed);
        for (int first = 0; first < kEnvs; first += lane_width<L>)
          step_block<L>(sim.model(), sim.layout(), sim.collision_plan(), sim.config(), timed, first,
                        ws);
      }
      timed_cpu = thread_cpu_seconds() - start;
      timed_hash = batch_state_hash(timed);
    }
    state = sim.make_state(kEnvs);
    for (int s = 0; s < kSteps; ++s) {
      update_pd_targets(sim.model(), scenario, state);
      for (int first = 0; first < kEnvs; first += lane_width<L>) {
        step_block<L>(sim.model(), sim.layout(), sim.collision_plan(), sim.config(), state, first,
                      ws);
        count +=
            flops::count_step(sim.model(), sim.layout(), sim.collision_plan(), sim.config(), ws);
        for (int lane = 0; lane < lane_width<L>; ++lane)
          lane_contacts += lane_get(ws.contacts.count, lane);
        block_steps += 1;
      }
    }
  }
  auto per = [&](double x) { return x / block_steps; };
  bench.counters["total"] = per(count.total());
  bench.counters["kinematics"] = per(count.kinematics);
  bench.counters["collision"] = per(count.collision);
  bench.counters["mass_matrix"] = per(count.mass_matrix);
  bench.counters["bias_forces"] = per(count.bias_forces);
  bench.counters["joint_forces"] = per(count.joint_forces);
  bench.counters["factor_solve"] = per(count.factor_solve);
  bench.counters["implicit_coriolis"] = per(count.implicit_coriolis);
  bench.counters["contacts"] = per(count.contacts);
  bench.counters["integrate"] = per(count.integrate);
  bench.counters["sin_cos"] = per(count.transcendental);
  bench.counters["fcl_calls"] = per(count.fcl_calls);
  bench.counters["block_slots"] = per(count.contact_slots);
  bench.counters["slot_dofs"] = count.slot_dofs / std::max(1.0, count.contact_slots);
  bench.counters["slot_path_terms"] = count.slot_path_terms / std::max(1.0, count.contact_slots);
  bench.counters["block_slots_squared"] = per(count.contact_slots_squared);
  bench.counters["lane_contacts"] = lane_contacts / (block_steps * lane_width<L>);
  bench.counters["env_steps_per_cpu_s"] = kEnvs * kSteps / timed_cpu;
  bench.counters["GFLOPS"] = count.total() * lane_width<L> / timed_cpu * 1e-9;
  bench.counters["flagged"] = state.flagged_count();
  // The two passes must have done the same work for the ratio to mean anything.
  if (batch_state_hash(state) != timed_hash)
    bench.SkipWithError("timed and counted passes diverged");
}
BENCHMARK(BM_FlopCensus)->Iterations(1)->Unit(benchmark::kMillisecond);

#define MPYR_STAGE_BENCH(name) \
  BENCHMARK(name<FloatPack>);  \
  BENCHMARK(name<double>)
MPYR_STAGE_BENCH(BM_StageKinematics);
MPYR_STAGE_BENCH(BM_StageCollision);
MPYR_STAGE_BENCH(BM_StageMassMatrix);
MPYR_STAGE_BENCH(BM_StageBiasForces);
MPYR_STAGE_BENCH(BM_StageJointForcesAndFactor);
MPYR_STAGE_BENCH(BM_StageContactSolve);
MPYR_STAGE_BENCH(BM_StageImplicitCoriolis);
MPYR_STAGE_BENCH(BM_StageImplicitCoriolisByColumns);
MPYR_STAGE_BENCH(BM_StageCoriolisDerivative);
MPYR_STAGE_BENCH(BM_StageCoriolisDerivativeByColumns);
MPYR_STAGE_BENCH(BM_StageIntegrate);

}  // namespace
}  // namespace mpyr::engine
