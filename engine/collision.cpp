// Collision stage over the lane type: plan construction, geom poses, narrow phase and slot
// compaction. Pairs where no lane of the block is within reach are skipped as a whole, which
// cannot change any result: their kernels would report no active contact.
#include "engine/collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/collision_fcl.hpp"
#include "engine/collision_primitives.hpp"

namespace mpyr::engine {

CollisionPlan CollisionPlan::build(const Model& model, const StepConfig& config) {
  CollisionPlan plan;
  const int ng = model.ngeom();
  plan.geom_bounding_radius.resize(ng);
  for (int g = 0; g < ng; ++g) plan.geom_bounding_radius[g] = bounding_radius(model.geom_type[g], model.geom_size[g]);
  for (int a = 0; a < ng; ++a) {
    for (int b = a + 1; b < ng; ++b) {
      const int body_a = model.geom_body[a], body_b = model.geom_body[b];
      if (body_a == body_b) continue;
      const bool compatible = (model.geom_contype[a] & model.geom_conaffinity[b]) ||
                              (model.geom_contype[b] & model.geom_conaffinity[a]);
      if (!compatible) continue;
      // MuJoCo's parent filter: a body does not collide with its parent unless that is the world.
      const bool parent_child = (model.body_parent[body_a] == body_b && body_b != 0) ||
                                (model.body_parent[body_b] == body_a && body_a != 0);
      if (parent_child || model.is_excluded(body_a, body_b)) continue;
      const bool world_pair = body_a == 0 && body_b == 0;
      if (world_pair) continue;
      const bool self_pair = body_a != 0 && body_b != 0;
      if (self_pair && !config.self_collision) continue;

      GeomType ta = model.geom_type[a], tb = model.geom_type[b];
      int ga = a, gb = b;
      // Order arguments as the kernels expect: plane first, then sphere before capsule before box.
      if (static_cast<int>(tb) < static_cast<int>(ta)) {
        std::swap(ta, tb);
        std::swap(ga, gb);
      }
      PairKernel kernel = PairKernel::Fcl;
      if (ta == GeomType::Plane) {
        if (tb == GeomType::Plane) continue;
        kernel = tb == GeomType::Sphere ? PairKernel::PlaneSphere
                 : tb == GeomType::Capsule ? PairKernel::PlaneCapsule
                                           : PairKernel::PlaneBox;
      } else if (ta == GeomType::Sphere && tb == GeomType::Sphere) {
        kernel = PairKernel::SphereSphere;
      } else if (ta == GeomType::Sphere && tb == GeomType::Capsule) {
        kernel = PairKernel::SphereCapsule;
      } else if (ta == GeomType::Capsule && tb == GeomType::Capsule) {
        kernel = PairKernel::CapsuleCapsule;
      }
      CollisionPair pair;
      pair.geom_a = ga;
      pair.geom_b = gb;
      pair.kernel = kernel;
      pair.margin = model.geom_margin[ga] + model.geom_margin[gb];
      // MuJoCo's pair condim is the larger of the two; condim 1 is a frictionless contact
      const int condim = std::max(model.geom_condim[ga], model.geom_condim[gb]);
      pair.friction =
          condim == 1 ? 0.0 : std::max(model.geom_friction[ga][0], model.geom_friction[gb][0]);
      pair.reach = plan.geom_bounding_radius[ga] + plan.geom_bounding_radius[gb] + pair.margin;
      plan.pairs.push_back(pair);
    }
  }
  return plan;
}

template <class L>
void geom_poses(const Model& model, const Kinematics<L>& kin, GeomPoses<L>& out) {
  for (int g = 0; g < model.ngeom(); ++g) {
    const int b = model.geom_body[g];
    out.position[g] = kin.body_pos[b] + mul(kin.body_rot[b], splat3<L>(model.geom_pos[g].data()));
    const Mat3<L> local = to_matrix(splat_quat<L>(model.geom_quat[g].data()));
    const Mat3<L>& r = kin.body_rot[b];
    Mat3<L> world;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        world.m[3 * i + j] = r.m[3 * i] * local.m[j] + r.m[3 * i + 1] * local.m[3 + j] + r.m[3 * i + 2] * local.m[6 + j];
    out.rotation[g] = world;
  }
}

namespace {

inline double lane_max_value(double x) { return x; }
inline double lane_max_value(const FloatPack& x) { return stdx::hmax(x); }

// Writes `candidate` into each lane's next free slot. Without a cap the set grows a slot when a
// lane needs one; with a cap (max_contacts > 0) a full lane's shallowest contact is replaced when
// the candidate is deeper, and the drop is counted.
template <class L>
void insert_candidate(ContactSet<L>& set, int cap, const ContactCandidate<L>& candidate, const L& distance,
                      const MaskOf<L>& active, const L& body_a, const L& body_b, const L& friction, const L& id) {
  if (!any_of(active)) return;
  // The slot the fullest active lane would take; grown up to the cap, if any.
  const int needed = static_cast<int>(lane_max_value(select(active, set.count, splat<L>(-1.0)))) + 1;
  const int grow_to = cap > 0 ? std::min(needed, cap) : needed;
  while (static_cast<int>(set.slots.size()) < grow_to) clear_slot(set.slots.emplace_back());
  const int capacity = cap > 0 ? cap : static_cast<int>(set.slots.size());
  const L full_count = splat<L>(capacity);
  const auto full = set.count >= full_count;
  L target = set.count;
  L worst_distance = splat<L>(-std::numeric_limits<double>::infinity());
  if (any_of(full && active)) {
    L worst_slot = splat<L>(0.0);
    worst_distance = set.slots[0].distance;
    for (int k = 1; k < capacity; ++k) {
      const auto shallower = set.slots[k].distance > worst_distance;
      worst_distance = select(shallower, set.slots[k].distance, worst_distance);
      worst_slot = select(shallower, splat<L>(k), worst_slot);
    }
    target = select(full, worst_slot, set.count);
  }
  const auto write = active && (!full || distance < worst_distance);
  const int last = std::min(capacity - 1, static_cast<int>(lane_max_value(select(active, target, splat<L>(0.0)))));
  for (int k = 0; k <= last; ++k) {
    const auto m = write && (target == splat<L>(k));
    if (!any_of(m)) continue;
    ContactSlot<L>& s = set.slots[k];
    s.active = select(m, splat<L>(1.0), s.active);
    s.id = select(m, id, s.id);
    s.body_a = select(m, body_a, s.body_a);
    s.body_b = select(m, body_b, s.body_b);
    s.position = select(m, candidate.position, s.position);
    s.normal = select(m, candidate.normal, s.normal);
    s.distance = select(m, distance, s.distance);
    s.friction = select(m, friction, s.friction);
  }
  const L one = splat<L>(1.0), zero = splat<L>(0.0);
  set.count += select(active && !full, one, zero);
  set.overflow += select(active && full, one, zero);
}

template <class L>
void insert(ContactSet<L>& set, int cap, const CollisionPair& pair, int pair_index, int candidate, const Model& model,
            const ContactCandidate<L>& c) {
  const L distance = c.distance - splat<L>(pair.margin);
  insert_candidate(set, cap, c, distance, distance < splat<L>(0.0), splat<L>(model.geom_body[pair.geom_a]),
                   splat<L>(model.geom_body[pair.geom_b]), splat<L>(pair.friction),
                   splat<L>(pair_index * kCandidatesPerPair + candidate));
}

template <class L>
PlaneGeom<L> plane_of(const GeomPoses<L>& poses, int g) {
  return {poses.position[g], column(poses.rotation[g], 2)};
}
template <class L>
SphereGeom<L> sphere_of(const Model& model, const GeomPoses<L>& poses, int g) {
  return {poses.position[g], splat<L>(model.geom_size[g][0])};
}
template <class L>
CapsuleGeom<L> capsule_of(const Model& model, const GeomPoses<L>& poses, int g) {
  return {poses.position[g], column(poses.rotation[g], 2), splat<L>(model.geom_size[g][0]),
          splat<L>(model.geom_size[g][1])};
}
template <class L>
BoxGeom<L> box_of(const Model& model, const GeomPoses<L>& poses, int g) {
  return {poses.position[g], poses.rotation[g], splat3<L>(model.geom_size[g].data())};
}

// Lanes whose geoms are within reach of each other (plane pairs: the other geom's centre is
// within reach of the plane).
template <class L>
MaskOf<L> within_reach(const Model& model, const CollisionPlan& plan, const GeomPoses<L>& poses,
                       const CollisionPair& pair) {
  const Vec3<L>& pb = poses.position[pair.geom_b];
  if (model.geom_type[pair.geom_a] == GeomType::Plane) {
    const PlaneGeom<L> plane = plane_of(poses, pair.geom_a);
    const L height = dot(pb - plane.point, plane.normal);
    return height < splat<L>(plan.geom_bounding_radius[pair.geom_b] + pair.margin);
  }
  const L reach = splat<L>(pair.reach);
  return squared_norm(pb - poses.position[pair.geom_a]) < reach * reach;
}

GeomShape shape_of(const Model& model, const GeomPoses<double>& poses, int g, int) {
  GeomShape s;
  s.type = model.geom_type[g];
  const auto& p = poses.position[g];
  s.position_world = {p.x, p.y, p.z};
  for (int k = 0; k < 9; ++k) s.rotation_world[k] = poses.rotation[g].m[k];
  s.size = model.geom_size[g];
  return s;
}
GeomShape shape_of(const Model& model, const GeomPoses<FloatPack>& poses, int g, int lane) {
  GeomShape s;
  s.type = model.geom_type[g];
  const auto& p = poses.position[g];
  s.position_world = {p.x[lane], p.y[lane], p.z[lane]};
  for (int k = 0; k < 9; ++k) s.rotation_world[k] = poses.rotation[g].m[k][lane];
  s.size = model.geom_size[g];
  return s;
}

// FCL pairs run per lane in double; each lane's candidates are inserted with a one-lane mask.
template <class L>
void collide_fcl_lanes(const Model& model, const CollisionPair& pair, int pair_index, const GeomPoses<L>& poses,
                       const MaskOf<L>& reach, int cap, ContactSet<L>& set) {
  for (int lane = 0; lane < lane_width<L>; ++lane) {
    if (!mask_get(reach, lane)) continue;
    const auto found = collide_fcl(shape_of(model, poses, pair.geom_a, lane), shape_of(model, poses, pair.geom_b, lane), 4);
    for (size_t index = 0; index < found.size(); ++index) {
      const auto& c = found[index];
      ContactCandidate<L> lc;
      L lane_id = splat<L>(0.0);
      lane_set(lane_id, lane, 1.0);
      lc.distance = splat<L>(c.distance);
      lc.normal = splat3<L>(c.normal.x, c.normal.y, c.normal.z);
      lc.position = splat3<L>(c.position.x, c.position.y, c.position.z);
      const L distance = lc.distance - splat<L>(pair.margin);
      const auto active = (lane_id > splat<L>(0.5)) && (distance < splat<L>(0.0));
      insert_candidate(set, cap, lc, distance, active, splat<L>(model.geom_body[pair.geom_a]),
                       splat<L>(model.geom_body[pair.geom_b]), splat<L>(pair.friction),
                       splat<L>(pair_index * kCandidatesPerPair + static_cast<int>(index)));
    }
  }
}

}  // namespace

template <class L>
void detect_contacts(const Model& model, const CollisionPlan& plan, const GeomPoses<L>& poses, int cap,
                     ContactSet<L>& contacts) {
  const L zero = splat<L>(0.0);
  contacts.count = zero;
  contacts.overflow = zero;
  // A slot is only written below its lane's count, so the last detection filled none at or past
  // its max_count: those are still clear.
  for (int k = 0; k < contacts.max_count; ++k) clear_slot(contacts.slots[k]);
  for (int p = 0; p < static_cast<int>(plan.pairs.size()); ++p) {
    const CollisionPair& pair = plan.pairs[p];
    const auto reach = within_reach(model, plan, poses, pair);
    if (!any_of(reach)) continue;
    const int a = pair.geom_a, b = pair.geom_b;
    switch (pair.kernel) {
      case PairKernel::PlaneSphere:
        insert(contacts, cap, pair, p, 0, model, collide_plane_sphere(plane_of(poses, a), sphere_of(model, poses, b)));
        break;
      case PairKernel::PlaneCapsule: {
        const auto found = collide_plane_capsule(plane_of(poses, a), capsule_of(model, poses, b));
        for (int k = 0; k < static_cast<int>(found.size()); ++k) insert(contacts, cap, pair, p, k, model, found[k]);
        break;
      }
      case PairKernel::PlaneBox: {
        const auto found = collide_plane_box(plane_of(poses, a), box_of(model, poses, b));
        for (int k = 0; k < static_cast<int>(found.size()); ++k) insert(contacts, cap, pair, p, k, model, found[k]);
        break;
      }
      case PairKernel::SphereSphere:
        insert(contacts, cap, pair, p, 0, model, collide_sphere_sphere(sphere_of(model, poses, a), sphere_of(model, poses, b)));
        break;
      case PairKernel::SphereCapsule:
        insert(contacts, cap, pair, p, 0, model,
               collide_sphere_capsule(sphere_of(model, poses, a), capsule_of(model, poses, b)));
        break;
      case PairKernel::CapsuleCapsule:
        insert(contacts, cap, pair, p, 0, model,
               collide_capsule_capsule(capsule_of(model, poses, a), capsule_of(model, poses, b)));
        break;
      case PairKernel::Fcl:
        collide_fcl_lanes(model, pair, p, poses, reach, cap, contacts);
        break;
    }
  }
  contacts.max_count = static_cast<int>(lane_max_value(contacts.count));
}

template void geom_poses<double>(const Model&, const Kinematics<double>&, GeomPoses<double>&);
template void geom_poses<FloatPack>(const Model&, const Kinematics<FloatPack>&, GeomPoses<FloatPack>&);
template void detect_contacts<double>(const Model&, const CollisionPlan&, const GeomPoses<double>&, int,
                                      ContactSet<double>&);
template void detect_contacts<FloatPack>(const Model&, const CollisionPlan&, const GeomPoses<FloatPack>&, int,
                                         ContactSet<FloatPack>&);

}  // namespace mpyr::engine
