// Stage 5 of step(): frictional contact as soft constraints (MuJoCo-style reference acceleration
// and regularisation), elliptic friction cone, projected Gauss-Seidel with a fixed sweep count on
// the Delassus matrix A = J M^-1 J^T (M including the implicit PD terms).
#pragma once

#include <vector>

#include "engine/block_data.hpp"
#include "engine/contact_set.hpp"
#include "engine/step_config.hpp"

namespace mpyr::engine {

template <class L>
struct ContactScratch {
  std::vector<L> jacobian;      // rows x nv: per contact normal, tangent1, tangent2
  std::vector<L> response;      // rows x nv: W = J L^-1 D^-1/2, so that A = W W^T
  std::vector<L> delassus;      // rows x rows
  std::vector<L> rhs, impulse, inverse_diagonal, regulariser;
  std::vector<L> coefficient;   // nv: +1/-1/0 per dof for the current contact's bodies
  std::vector<L> moves;         // nv: 1 where the dof moves either body of the current contact
  std::vector<L> inverse_sqrt_pivot;  // nv: D^-1/2 of the factorisation
  std::vector<std::vector<int>> slot_dofs;  // per slot: dofs on which its rows can be nonzero
  int capacity = 0;                         // slots the arrays hold
  void reserve(const Model& model, int max_contacts);  // grows to at least max_contacts slots
};

// factor: L^T D L of the augmented mass matrix; qacc: the unconstrained acceleration.
// warm_id / warm_impulse: the previous step's warm_slots slot ids and impulses (3 per slot); a
// contact whose id was active then starts from its old impulses, so resting contacts converge
// over steps. Outputs: constraint_force (nv) = J^T lambda, the generalized contact force; impulse
// (3 per slot of the block's max_count) for the next warm start; contact_force_normal per slot,
// the normal force (N). Both output arrays hold at least contacts.max_count slots.
template <class L>
void solve_contacts(const Model& model, const TreeLayout& layout, const StepConfig& config,
                    const Kinematics<L>& kin, const ContactSet<L>& contacts, const L* factor, const L* qvel,
                    const L* qacc, int warm_slots, const L* warm_id, const L* warm_impulse, L* constraint_force,
                    L* impulse, L* contact_force_normal, ContactScratch<L>& scratch);

}  // namespace mpyr::engine
