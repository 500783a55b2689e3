// step(): one physics step for every environment of a batch. Composes the stages in MuJoCo's
// order — kinematics, collision, mass matrix and bias forces, implicit joint forces, contact
// solve, integration — over lane blocks, in parallel with OpenMP. Each block is independent, so
// results are identical for any thread count and any batch size.
#pragma once

#include <memory>
#include <vector>

#include "engine/batch_state.hpp"
#include "engine/bias_derivative.hpp"
#include "engine/collision.hpp"
#include "engine/contact_solver.hpp"
#include "engine/step_config.hpp"

namespace mpyr::engine {

// Scratch for one lane block; one per thread.
template <class L>
struct StepWorkspace {
  std::vector<L> qpos, qvel, target, applied, mass_matrix, bias, force, qacc, contact_normal_force;
  std::vector<L> next_qpos, next_qvel;  // integrated state, kept apart until the lane is checked
  std::vector<L> constraint_force;      // J^T lambda
  std::vector<L> warm_id, warm_impulse, solved_impulse;  // contact warm start in and out
  int warm_slots = 0;                   // slots of warm_id / warm_impulse loaded by the last step
  // A block with lanes that substep keeps its full step here while they do.
  std::vector<L> start_qpos, start_qvel, full_qpos, full_qvel, full_id, full_impulse;
  std::vector<L> implicit_lower, implicit_upper;  // M + h D, tree-sparse nonsymmetric (LU in place)
  BiasDerivativeScratch<L> bias_derivative;
  Kinematics<L> kin;
  Velocities<L> vel;
  std::vector<SpatialInertia<L>> composite;
  std::vector<Force<L>> body_force;
  GeomPoses<L> geoms;
  ContactSet<L> contacts;
  ContactScratch<L> contact_scratch;
  StepWorkspace(const Model& model, const TreeLayout& layout, const StepConfig& config);
};

// The per-block pipeline (exposed for tests and benchmarks). Loads the block starting at env
// `first_env`, advances it by one step and stores it back.
template <class L>
void step_block(const Model& model, const TreeLayout& layout, const CollisionPlan& plan, const StepConfig& config,
                BatchState<RealOf<L>>& state, int first_env, StepWorkspace<L>& ws);

// Real = float runs FloatPack lanes (fast path); Real = double runs scalar double lanes.
template <class Real>
class Simulator {
 public:
  using Lane = std::conditional_t<std::is_same_v<Real, float>, FloatPack, double>;
  static constexpr int kLaneWidth = lane_width<Lane>;

  Simulator(Model model, StepConfig config);
  const Model& model() const { return model_; }
  const StepConfig& config() const { return config_; }
  const TreeLayout& layout() const { return layout_; }
  const CollisionPlan& collision_plan() const { return plan_; }

  BatchState<Real> make_state(int num_envs) const {
    return BatchState<Real>(model_, num_envs, kLaneWidth);
  }
  // `substeps` physics steps for every environment. Each lane block runs all of them in a row
  // while its data is in cache, with one parallel region instead of one per step; the result is
  // bit-identical to calling step(state) `substeps` times, as long as nothing changes the state
  // (e.g. PD targets) in between.
  void step(BatchState<Real>& state, int substeps = 1);
  // Resets the listed environments to the reference configuration; others are untouched.
  void reset(BatchState<Real>& state, const std::vector<int>& envs) const;

 private:
  Model model_;
  StepConfig config_;
  TreeLayout layout_;
  CollisionPlan plan_;
  std::vector<std::unique_ptr<StepWorkspace<Lane>>> workspaces_;  // one per OpenMP thread
};

}  // namespace mpyr::engine
