// Stage 2 of step(): collision detection. A CollisionPlan, built once, lists every geom pair that
// may touch (contype/conaffinity, no parent-child or same-body pairs, MJCF exclusions) with the
// kernel that handles it. detect_contacts() runs the plan over a lane block: a bounding-sphere
// test, the analytic lane kernel (or FCL per lane for pairs without one), and per-lane compaction
// of active contacts into the slots of a ContactSet.
#pragma once

#include <vector>

#include "engine/block_data.hpp"
#include "engine/contact_set.hpp"
#include "engine/step_config.hpp"

namespace mpyr::engine {

enum class PairKernel : unsigned char {
  PlaneSphere, PlaneCapsule, PlaneBox, SphereSphere, SphereCapsule, CapsuleCapsule, Fcl
};

struct CollisionPair {
  int geom_a, geom_b;  // kernel argument order: the normal points from a to b
  PairKernel kernel;
  double margin;       // sum of the geoms' margins (m)
  double friction;     // max of the geoms' sliding friction
  double reach;        // bounding radius sum + margin (m); infinite for planes
};

// Candidate ids (ContactSlot::id, BatchState::contacts): pair index * kCandidatesPerPair + the
// candidate's index within the pair.
constexpr int kCandidatesPerPair = 8;

struct CollisionPlan {
  std::vector<CollisionPair> pairs;
  std::vector<double> geom_bounding_radius;
  static CollisionPlan build(const Model& model, const StepConfig& config);
};

// World poses of every geom of a block (from forward_kinematics).
template <class L>
struct GeomPoses {
  std::vector<Vec3<L>> position;
  std::vector<Mat3<L>> rotation;
  void resize(const Model& m) {
    position.resize(m.ngeom());
    rotation.resize(m.ngeom());
  }
};

template <class L>
void geom_poses(const Model& model, const Kinematics<L>& kin, GeomPoses<L>& out);

// Fills `contacts` with every active candidate of the block, growing its slots as needed. With
// max_contacts > 0 (a fixed cap per lane, StepConfig::max_contacts) a lane with more active
// candidates than that keeps the deepest: its shallowest contact is replaced and overflow counted.
template <class L>
void detect_contacts(const Model& model, const CollisionPlan& plan, const GeomPoses<L>& poses, int max_contacts,
                     ContactSet<L>& contacts);

}  // namespace mpyr::engine
