// The step pipeline over lane blocks, and the Simulator that owns model-derived tables and
// per-thread workspaces.
#include "engine/step.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/bias_forces.hpp"
#include "engine/factorization.hpp"
#include "engine/integration.hpp"
#include "engine/joint_forces.hpp"
#include "engine/kinematics.hpp"
#include "engine/mass_matrix.hpp"

namespace mpyr::engine {
namespace {

// Grows a per-thread scratch vector; it never shrinks, so steady state allocates nothing.
template <class L>
void ensure_size(std::vector<L>& v, int n) {
  if (static_cast<int>(v.size()) < n) v.resize(static_cast<size_t>(n));
}

}  // namespace

template <class L>
StepWorkspace<L>::StepWorkspace(const Model& model, const TreeLayout& layout, const StepConfig& config) {
  qpos.resize(model.nq);
  qvel.resize(model.nv);
  target.resize(model.nu());
  applied.resize(model.nv);
  mass_matrix.resize(layout.nnz());
  bias.resize(model.nv);
  force.resize(model.nv);
  qacc.resize(model.nv);
  constraint_force.resize(model.nv);
  implicit_lower.resize(layout.nnz());
  implicit_upper.resize(layout.nnz());
  bias_derivative.resize(model);
  kin.resize(model);
  vel.resize(model);
  composite.resize(model.nbody());
  body_force.resize(model.nbody());
  geoms.resize(model);
  // Contact arrays start small and grow with the largest block contact count seen.
  contacts.slots.reserve(config.max_contacts > 0 ? config.max_contacts : 32);
}

namespace {

// ws.warm_* <- the contacts ws.contacts and ws.solved_impulse hold (the warm start of the next step).
template <class L>
void carry_warm_start(StepWorkspace<L>& ws) {
  const int nc = ws.contacts.max_count;
  ws.warm_slots = nc;
  ensure_size(ws.warm_id, nc);
  ensure_size(ws.warm_impulse, 3 * nc);
  for (int k = 0; k < nc; ++k) {
    const ContactSlot<L>& slot = ws.contacts.slots[k];
    ws.warm_id[k] = select(slot.active > splat<L>(0.5), slot.id, splat<L>(-1.0));
  }
  for (int r = 0; r < 3 * nc; ++r) ws.warm_impulse[r] = ws.solved_impulse[r];
}

// One step of config.timestep from ws.qpos / ws.qvel / ws.target / ws.applied, warm-started from
// ws.warm_*: leaves the integrated state in ws.next_qpos / ws.next_qvel, the contacts in ws.contacts
// and their forces in ws.solved_impulse. Returns the lanes whose new state is finite and within
// the speed bounds.
template <class L>
MaskOf<L> advance_block(const Model& model, const TreeLayout& layout, const CollisionPlan& plan,
                        const StepConfig& config, StepWorkspace<L>& ws) {
  forward_kinematics(model, layout, ws.qpos.data(), ws.kin);
  body_velocities(model, ws.kin, ws.qvel.data(), ws.vel);
  if (config.contacts) {
    geom_poses(model, ws.kin, ws.geoms);
    detect_contacts(model, plan, ws.geoms, config.max_contacts, ws.contacts);
  } else {
    ws.contacts.max_count = 0;
    ws.contacts.count = splat<L>(0.0);
    ws.contacts.overflow = splat<L>(0.0);
  }

  mass_matrix(model, layout, ws.kin, ws.composite.data(), ws.mass_matrix.data());
  bias_forces(model, ws.kin, ws.vel, ws.qvel.data(), ws.body_force.data(), ws.bias.data());
  for (int i = 0; i < model.nv; ++i) ws.force[i] = ws.applied[i] - ws.bias[i];
  joint_forces(model, layout, config, ws.qpos.data(), ws.qvel.data(), ws.target.data(), ws.force.data(),
               ws.mass_matrix.data());

  if (config.implicit_coriolis) {
    ws.implicit_lower = ws.mass_matrix;
    ws.implicit_upper = ws.mass_matrix;
    add_bias_velocity_derivative(model, layout, ws.kin, ws.vel, ws.composite.data(), ws.qvel.data(),
                                 config.timestep, ws.implicit_lower.data(), ws.implicit_upper.data(),
                                 ws.bias_derivative);
  }

  // Contacts are solved against the symmetric augmented M (as MuJoCo's implicit integrator does
  // with its constraint solver); the total force is then solved with M + h D where enabled.
  factorize_ldl(layout, ws.mass_matrix.data());
  for (int i = 0; i < model.nv; ++i) ws.qacc[i] = ws.force[i];
  solve_ldl(layout, ws.mass_matrix.data(), ws.qacc.data());
  const int nc = ws.contacts.max_count;
  ensure_size(ws.solved_impulse, 3 * nc);
  ensure_size(ws.contact_normal_force, nc);
  solve_contacts(model, layout, config, ws.kin, ws.contacts, ws.mass_matrix.data(), ws.qvel.data(), ws.qacc.data(),
                 ws.warm_slots, ws.warm_id.data(), ws.warm_impulse.data(), ws.constraint_force.data(),
                 ws.solved_impulse.data(), ws.contact_normal_force.data(), ws.contact_scratch);
  const bool constrained = nc > 0;
  if (config.implicit_coriolis) {
    for (int i = 0; i < model.nv; ++i) ws.qacc[i] = ws.force[i] + ws.constraint_force[i];
    factorize_lu(layout, ws.implicit_lower.data(), ws.implicit_upper.data());
    solve_lu(layout, ws.implicit_lower.data(), ws.implicit_upper.data(), ws.qacc.data());
  } else if (constrained) {
    std::vector<L>& correction = ws.constraint_force;
    solve_ldl(layout, ws.mass_matrix.data(), correction.data());
    for (int i = 0; i < model.nv; ++i) ws.qacc[i] += correction[i];
  }

  // Integrate into copies so that a lane that goes bad can keep its last good state.
  ws.next_qpos = ws.qpos;
  ws.next_qvel = ws.qvel;
  integrate(model, config.timestep, ws.qacc.data(), ws.next_qpos.data(), ws.next_qvel.data());

  auto healthy = is_finite(ws.next_qpos[0]);
  for (int i = 1; i < model.nq; ++i) healthy = healthy && is_finite(ws.next_qpos[i]);
  const L max_linear = splat<L>(config.max_linear_speed), max_angular = splat<L>(config.max_angular_speed);
  for (int d = 0; d < model.nv; ++d) {
    healthy = healthy && is_finite(ws.next_qvel[d]) &&
              (lane_abs(ws.next_qvel[d]) <= (model.dof_is_linear(d) ? max_linear : max_angular));
  }
  return healthy;
}

// The lanes whose fastest rotational dof turns more than config.substep_angle in one step.
template <class L>
MaskOf<L> needs_substeps(const Model& model, const StepConfig& config, const std::vector<L>& qvel) {
  L fastest = splat<L>(0.0);
  for (int d = 0; d < model.nv; ++d)
    if (!model.dof_is_linear(d)) fastest = lane_max(fastest, lane_abs(qvel[d]));
  return fastest * splat<L>(config.timestep) > splat<L>(config.substep_angle);
}

}  // namespace

template <class L>
void step_block(const Model& model, const TreeLayout& layout, const CollisionPlan& plan, const StepConfig& config,
                BatchState<RealOf<L>>& state, int first_env, StepWorkspace<L>& ws) {
  using Real = RealOf<L>;
  const size_t stride = state.stride;
  auto at = [&](auto& array, int coord) -> Real* { return array.data() + coord * stride + first_env; };
  for (int i = 0; i < model.nq; ++i) ws.qpos[i] = load<L>(at(state.qpos, i));
  for (int i = 0; i < model.nv; ++i) ws.qvel[i] = load<L>(at(state.qvel, i));
  for (int i = 0; i < model.nu(); ++i) ws.target[i] = load<L>(at(state.target, i));
  for (int i = 0; i < model.nv; ++i) ws.applied[i] = load<L>(at(state.applied_force, i));
  constexpr int lanes = lane_width<L>;
  if (state.lane_width != lanes) {
    throw std::invalid_argument("step: batch state has blocks of " + std::to_string(state.lane_width) +
                                " envs, the lane type " + std::to_string(lanes));
  }
  ContactRecord<Real>& record = state.contacts[static_cast<size_t>(first_env / lanes)];
  // ws.warm_* <- the block's contact record: the warm start of the step (and of its first substep)
  auto load_warm_start = [&] {
    ws.warm_slots = record.slots;
    ensure_size(ws.warm_id, record.slots);
    ensure_size(ws.warm_impulse, 3 * record.slots);
    for (int k = 0; k < record.slots; ++k) ws.warm_id[k] = load<L>(record.id.data() + static_cast<size_t>(k) * lanes);
    for (int r = 0; r < 3 * record.slots; ++r) {
      ws.warm_impulse[r] = load<L>(record.impulse.data() + static_cast<size_t>(r) * lanes);
    }
  };
  load_warm_start();
  L was_flagged = splat<L>(0.0);
  for (int lane = 0; lane < lanes; ++lane) lane_set(was_flagged, lane, state.flagged[first_env + lane]);
  const auto frozen = was_flagged > splat<L>(0.5);

  auto healthy = advance_block(model, layout, plan, config, ws);
  carry_warm_start(ws);  // the full step's contacts, as the next step's warm start
  L contact_count = ws.contacts.count, contact_overflow = ws.contacts.overflow;

  // Lanes spinning too fast for one step (h |omega| > substep_angle, near the hinge triples'
  // singular poses: docs/physics.md) take the step again as `substeps` steps of h / substeps. The
  // block runs them only when one of its lanes needs it, and every other lane keeps its full step,
  // so an env's trajectory still depends on its own state alone.
  const auto fine = needs_substeps(model, config, ws.qvel) && !frozen;
  const bool substepped = config.substeps > 1 && any_of(fine);
  if (substepped) {
    ws.full_qpos = ws.next_qpos;
    ws.full_qvel = ws.next_qvel;
    const int full_slots = ws.warm_slots;
    ws.full_id.assign(ws.warm_id.begin(), ws.warm_id.begin() + full_slots);
    ws.full_impulse.assign(ws.warm_impulse.begin(), ws.warm_impulse.begin() + 3 * full_slots);
    ws.start_qpos = ws.qpos;
    ws.start_qvel = ws.qvel;
    load_warm_start();  // the first substep warm-starts from the record, like the full step
    StepConfig sub = config;
    sub.timestep = config.timestep / config.substeps;
    auto sub_healthy = healthy || !healthy;  // all lanes
    L sub_overflow = splat<L>(0.0);
    for (int s = 0; s < config.substeps; ++s) {
      sub_healthy = sub_healthy && advance_block(model, layout, plan, sub, ws);
      sub_overflow += ws.contacts.overflow;
      carry_warm_start(ws);
      // Only the fine lanes move on; the others repeat the first substep from their start state.
      for (int i = 0; i < model.nq; ++i) ws.qpos[i] = select(fine, ws.next_qpos[i], ws.start_qpos[i]);
      for (int i = 0; i < model.nv; ++i) ws.qvel[i] = select(fine, ws.next_qvel[i], ws.start_qvel[i]);
    }
    for (int i = 0; i < model.nq; ++i) ws.next_qpos[i] = select(fine, ws.qpos[i], ws.full_qpos[i]);
    for (int i = 0; i < model.nv; ++i) ws.next_qvel[i] = select(fine, ws.qvel[i], ws.full_qvel[i]);
    ws.qpos = ws.start_qpos;
    ws.qvel = ws.start_qvel;
    healthy = (fine && sub_healthy) || (!fine && healthy);
    contact_count = select(fine, ws.contacts.count, contact_count);
    contact_overflow = select(fine, sub_overflow, contact_overflow);
    // The record: the last substep's contacts in the fine lanes, the full step's in the others.
    const int sub_slots = ws.warm_slots;
    const int slots = std::max(full_slots, sub_slots);
    ensure_size(ws.warm_id, slots);
    ensure_size(ws.warm_impulse, 3 * slots);
    const L none = splat<L>(-1.0), zero = splat<L>(0.0);
    for (int k = 0; k < slots; ++k) {
      const L sub_id = k < sub_slots ? ws.warm_id[k] : none;
      const L full_id = k < full_slots ? ws.full_id[k] : none;
      ws.warm_id[k] = select(fine, sub_id, full_id);
      for (int r = 0; r < 3; ++r) {
        const L sub_f = k < sub_slots ? ws.warm_impulse[3 * k + r] : zero;
        const L full_f = k < full_slots ? ws.full_impulse[3 * k + r] : zero;
        ws.warm_impulse[3 * k + r] = select(fine, sub_f, full_f);
      }
    }
    ws.warm_slots = slots;
  }

  const auto advance = healthy && !frozen;
  const int nc = ws.warm_slots;
  record.resize(nc, lanes);
  for (int k = 0; k < nc; ++k) store(ws.warm_id[k], record.id.data() + static_cast<size_t>(k) * lanes);
  for (int r = 0; r < 3 * nc; ++r) store(ws.warm_impulse[r], record.impulse.data() + static_cast<size_t>(r) * lanes);
  for (int i = 0; i < model.nq; ++i) store(select(advance, ws.next_qpos[i], ws.qpos[i]), at(state.qpos, i));
  for (int i = 0; i < model.nv; ++i) store(select(advance, ws.next_qvel[i], ws.qvel[i]), at(state.qvel, i));
  for (int lane = 0; lane < lanes; ++lane) {
    const int e = first_env + lane;
    if (!mask_get(advance, lane)) state.flagged[e] = 1;
    else state.steps[e] += 1;
    state.contact_count[e] = static_cast<std::int32_t>(lane_get(contact_count, lane));
    state.contact_overflow[e] += static_cast<std::int32_t>(lane_get(contact_overflow, lane));
    state.substepped[e] += substepped && mask_get(fine, lane) ? 1 : 0;
  }
}

template <class Real>
Simulator<Real>::Simulator(Model model, StepConfig config)
    : model_(std::move(model)), config_(config), layout_(TreeLayout::build(model_)),
      plan_(CollisionPlan::build(model_, config_)) {
  if (model_.timestep_from_file && model_.timestep != config_.timestep)
    throw std::invalid_argument(
        model_.source_path + ": <option timestep=\"" + std::to_string(model_.timestep) +
        "\"> differs from the step config's " + std::to_string(config_.timestep) +
        " s; step at the file's timestep (--dt) or remove the option");
  model_.timestep = config_.timestep;
}

template <class Real>
void Simulator<Real>::step(BatchState<Real>& state, int substeps) {
  const int blocks = state.stride / kLaneWidth;
  const int threads = omp_get_max_threads();
  while (static_cast<int>(workspaces_.size()) < threads) {
    workspaces_.push_back(std::make_unique<StepWorkspace<Lane>>(model_, layout_, config_));
  }
  // Blocks are handed out one at a time: their cost follows their contacts (a block of fallen
  // humanoids solves several times the rows of a standing one), so a static split leaves one thread
  // waiting. Which thread steps a block does not matter: a workspace holds scratch only.
#pragma omp parallel for schedule(dynamic, 1) if (blocks > 1)
  for (int block = 0; block < blocks; ++block) {
    StepWorkspace<Lane>& ws = *workspaces_[omp_get_thread_num()];
    for (int s = 0; s < substeps; ++s) step_block<Lane>(model_, layout_, plan_, config_, state, block * kLaneWidth, ws);
  }
}

template <class Real>
void Simulator<Real>::reset(BatchState<Real>& state, const std::vector<int>& envs) const {
  for (int e : envs) state.reset_env(model_, e);
}

template struct StepWorkspace<double>;
template struct StepWorkspace<FloatPack>;
template class Simulator<double>;
template class Simulator<float>;

}  // namespace mpyr::engine
