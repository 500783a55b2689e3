// Narrow-phase throughput: the analytic kernels in FloatPack (16 pairs per call) and double, side
// by side with FCL 0.7 on the same pairs (raw fcl::collide / fcl::distance on prebuilt objects,
// and our collide_fcl wrapper), so that the ratio can be quoted. Figures in docs/collision.md.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <Eigen/Dense>
#include <memory>
#include <random>
#include <vector>

#include "engine/collision_fcl.hpp"
#include "engine/collision_primitives.hpp"

namespace mpyr::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr int kPairs = 1024;  // per pair type: 64 FloatPacks, small enough to stay in L1/L2
constexpr int kLanes = lane_width<FloatPack>;
static_assert(kPairs % kLanes == 0);

// One geom of a pair in every representation the benchmarks need.
struct Placed {
  GeomShape shape;
  std::unique_ptr<fcl::CollisionObjectd> object;
};

Placed place(GeomType type, const Vector3d& position, const Matrix3d& rotation, const Vec3d& size) {
  Placed p;
  p.shape.type = type;
  p.shape.position_world = {position.x(), position.y(), position.z()};
  for (int k = 0; k < 9; ++k) p.shape.rotation_world[k] = rotation(k / 3, k % 3);
  p.shape.size = size;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  switch (type) {
    case GeomType::Plane:
      geometry = std::make_shared<fcl::Halfspaced>(Vector3d::UnitZ(), 0.0);
      break;
    case GeomType::Sphere:
      geometry = std::make_shared<fcl::Sphered>(size[0]);
      break;
    case GeomType::Capsule:
      geometry = std::make_shared<fcl::Capsuled>(size[0], 2.0 * size[1]);
      break;
    case GeomType::Box:
      geometry = std::make_shared<fcl::Boxd>(2.0 * size[0], 2.0 * size[1], 2.0 * size[2]);
      break;
  }
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = rotation;
  tf.translation() = position;
  p.object = std::make_unique<fcl::CollisionObjectd>(geometry, tf);
  return p;
}

enum class Pair {
  PlaneSphere,
  PlaneCapsule,
  PlaneBox,
  SphereSphere,
  SphereCapsule,
  CapsuleCapsule
};

// Random humanoid-sized pairs near contact (about half penetrating), seeded.
struct PairSet {
  std::vector<Placed> a, b;
};

PairSet make_pairs(Pair kind) {
  std::mt19937_64 engine(static_cast<std::uint64_t>(kind) + 7);
  std::uniform_real_distribution<double> unit_interval(0.0, 1.0);
  std::normal_distribution<double> normal;
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit_interval(engine); };
  auto rotation = [&] {
    return Eigen::Quaterniond(normal(engine), normal(engine), normal(engine), normal(engine))
        .normalized()
        .toRotationMatrix();
  };
  PairSet set;
  for (int i = 0; i < kPairs; ++i) {
    const Matrix3d ra = rotation(), rb = rotation();
    const Vector3d ca(uniform(-1, 1), uniform(-1, 1), uniform(0, 1));
    const double r1 = uniform(0.03, 0.1), r2 = uniform(0.03, 0.1), h1 = uniform(0.0, 0.2),
                 h2 = uniform(0.0, 0.2);
    const Vector3d direction = rb.col(0);
    const Vector3d ground_point(ca.x(), ca.y(), 0.0);
    switch (kind) {
      case Pair::PlaneSphere:
        set.a.push_back(place(GeomType::Plane, Vector3d::Zero(), Matrix3d::Identity(), {0, 0, 0}));
        set.b.push_back(place(GeomType::Sphere,
                              ground_point + Vector3d(0, 0, r1 + uniform(-0.03, 0.03)), ra,
                              {r1, 0, 0}));
        break;
      case Pair::PlaneCapsule:
        set.a.push_back(place(GeomType::Plane, Vector3d::Zero(), Matrix3d::Identity(), {0, 0, 0}));
        set.b.push_back(place(GeomType::Capsule, ground_point + Vector3d(0, 0, uniform(0.0, 0.2)),
                              ra, {r1, h1, 0}));
        break;
      case Pair::PlaneBox:
        set.a.push_back(place(GeomType::Plane, Vector3d::Zero(), Matrix3d::Identity(), {0, 0, 0}));
        set.b.push_back(place(GeomType::Box, ground_point + Vector3d(0, 0, uniform(0.0, 0.15)), ra,
                              {0.05, 0.04, 0.09}));
        break;
      case Pair::SphereSphere:
        set.a.push_back(place(GeomType::Sphere, ca, ra, {r1, 0, 0}));
        set.b.push_back(place(GeomType::Sphere, ca + (r1 + r2 + uniform(-0.03, 0.03)) * direction,
                              rb, {r2, 0, 0}));
        break;
      case Pair::SphereCapsule:
        set.a.push_back(place(GeomType::Sphere, ca, ra, {r1, 0, 0}));
        set.b.push_back(place(GeomType::Capsule, ca + (r1 + r2 + uniform(-0.03, 0.1)) * direction,
                              rb, {r2, h2, 0}));
        break;
      case Pair::CapsuleCapsule:
        set.a.push_back(place(GeomType::Capsule, ca, ra, {r1, h1, 0}));
        set.b.push_back(place(GeomType::Capsule, ca + (r1 + r2 + uniform(0.0, 0.2)) * direction, rb,
                              {r2, h2, 0}));
        break;
    }
  }
  return set;
}

const PairSet& pairs(Pair kind) {
  static const std::vector<PairSet> all = [] {
    std::vector<PairSet> v;
    for (Pair k : {Pair::PlaneSphere, Pair::PlaneCapsule, Pair::PlaneBox, Pair::SphereSphere,
                   Pair::SphereCapsule, Pair::CapsuleCapsule})
      v.push_back(make_pairs(k));
    return v;
  }();
  return all[static_cast<int>(kind)];
}

// ---- lane-type geometry from the placed shapes ----
template <class L>
Vec3<L> lane_vec(const std::vector<Placed>& geoms, int first, Vec3d (*get)(const GeomShape&)) {
  Vec3<L> v{};
  for (int i = 0; i < lane_width<L>; ++i) {
    const Vec3d x = get(geoms[first + i].shape);
    lane_set(v.x, i, x[0]);
    lane_set(v.y, i, x[1]);
    lane_set(v.z, i, x[2]);
  }
  return v;
}
template <class L>
L lane_scalar(const std::vector<Placed>& geoms, int first, int size_index) {
  L v{};
  for (int i = 0; i < lane_width<L>; ++i) lane_set(v, i, geoms[first + i].shape.size[size_index]);
  return v;
}
Vec3d position_of(const GeomShape& g) { return g.position_world; }
Vec3d z_axis_of(const GeomShape& g) {
  return {g.rotation_world[2], g.rotation_world[5], g.rotation_world[8]};
}
Vec3d size_of(const GeomShape& g) { return g.size; }

template <class L>
PlaneGeom<L> plane_at(const std::vector<Placed>& g, int first) {
  return {lane_vec<L>(g, first, position_of), lane_vec<L>(g, first, z_axis_of)};
}
template <class L>
SphereGeom<L> sphere_at(const std::vector<Placed>& g, int first) {
  return {lane_vec<L>(g, first, position_of), lane_scalar<L>(g, first, 0)};
}
template <class L>
CapsuleGeom<L> capsule_at(const std::vector<Placed>& g, int first) {
  return {lane_vec<L>(g, first, position_of), lane_vec<L>(g, first, z_axis_of),
          lane_scalar<L>(g, first, 0), lane_scalar<L>(g, first, 1)};
}
template <class L>
BoxGeom<L> box_at(const std::vector<Placed>& g, int first) {
  BoxGeom<L> box{lane_vec<L>(g, first, position_of), {}, lane_vec<L>(g, first, size_of)};
  for (int k = 0; k < 9; ++k)
    for (int i = 0; i < lane_width<L>; ++i)
      lane_set(box.rotation.m[k], i, g[first + i].shape.rotation_world[k]);
  return box;
}

// Runs `kernel` over all pairs of `kind` (inputs converted once, outside the timed loop).
template <class L, class Kernel, class MakeA, class MakeB>
void run_kernel(benchmark::State& state, Pair kind, int candidates_per_pair, MakeA make_a,
                MakeB make_b, Kernel kernel) {
  const PairSet& set = pairs(kind);
  using A = decltype(make_a(set.a, 0));
  using B = decltype(make_b(set.b, 0));
  std::vector<A> a;
  std::vector<B> b;
  for (int first = 0; first < kPairs; first += lane_width<L>) {
    a.push_back(make_a(set.a, first));
    b.push_back(make_b(set.b, first));
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      auto result = kernel(a[i], b[i]);
      benchmark::DoNotOptimize(result);
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
  state.counters["contacts_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kPairs * candidates_per_pair,
                         benchmark::Counter::kIsRate);
}

#define MPYR_KERNEL_BENCH(NAME, KIND, CANDIDATES, MAKE_A, MAKE_B, KERNEL)    \
  template <class L>                                                         \
  void NAME(benchmark::State& state) {                                       \
    run_kernel<L>(                                                           \
        state, KIND, CANDIDATES,                                             \
        [](const std::vector<Placed>& g, int i) { return MAKE_A<L>(g, i); }, \
        [](const std::vector<Placed>& g, int i) { return MAKE_B<L>(g, i); }, \
        [](const auto& x, const auto& y) { return KERNEL(x, y); });          \
  }                                                                          \
  BENCHMARK_TEMPLATE(NAME, FloatPack);                                       \
  BENCHMARK_TEMPLATE(NAME, double);

MPYR_KERNEL_BENCH(BM_PlaneSphere, Pair::PlaneSphere, 1, plane_at, sphere_at, collide_plane_sphere)
MPYR_KERNEL_BENCH(BM_PlaneCapsule, Pair::PlaneCapsule, 2, plane_at, capsule_at,
                  collide_plane_capsule)
MPYR_KERNEL_BENCH(BM_PlaneBox, Pair::PlaneBox, 4, plane_at, box_at, collide_plane_box)
MPYR_KERNEL_BENCH(BM_SphereSphere, Pair::SphereSphere, 1, sphere_at, sphere_at,
                  collide_sphere_sphere)
MPYR_KERNEL_BENCH(BM_SphereCapsule, Pair::SphereCapsule, 1, sphere_at, capsule_at,
                  collide_sphere_capsule)
MPYR_KERNEL_BENCH(BM_CapsuleCapsule, Pair::CapsuleCapsule, 1, capsule_at, capsule_at,
                  collide_capsule_capsule)

// ---- FCL on the same pairs, one pair per call ----

// Raw FCL: fcl::collide with a contact request on prebuilt objects (what a caller holding FCL
// objects pays), or fcl::distance where that is FCL's accurate query (capsule-capsule, whose
// fcl::collide goes through MPR; see docs/collision.md).
void BM_FclRaw(benchmark::State& state, Pair kind, bool use_distance) {
  const PairSet& set = pairs(kind);
  std::size_t contacts = 0;
  for (auto _ : state) {
    for (int i = 0; i < kPairs; ++i) {
      if (use_distance) {
        fcl::DistanceRequestd request(true);
        fcl::DistanceResultd result;
        fcl::distance(set.a[i].object.get(), set.b[i].object.get(), request, result);
        benchmark::DoNotOptimize(result.min_distance);
        ++contacts;
      } else {
        fcl::CollisionRequestd request(4, true);
        fcl::CollisionResultd result;
        fcl::collide(set.a[i].object.get(), set.b[i].object.get(), request, result);
        contacts += result.numContacts();
        benchmark::DoNotOptimize(result);
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
  state.counters["contacts_per_s"] =
      benchmark::Counter(static_cast<double>(contacts), benchmark::Counter::kIsRate);
}

// Our FCL narrow phase (GeomShape in, candidates out, FCL objects built per call).
void BM_CollideFcl(benchmark::State& state, Pair kind) {
  const PairSet& set = pairs(kind);
  std::size_t contacts = 0;
  for (auto _ : state) {
    for (int i = 0; i < kPairs; ++i) {
      const auto candidates = collide_fcl(set.a[i].shape, set.b[i].shape, 4);
      contacts += candidates.size();
      benchmark::DoNotOptimize(candidates.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
  state.counters["contacts_per_s"] =
      benchmark::Counter(static_cast<double>(contacts), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_FclRaw, PlaneSphere_collide, Pair::PlaneSphere, false);
BENCHMARK_CAPTURE(BM_FclRaw, PlaneCapsule_collide, Pair::PlaneCapsule, false);
BENCHMARK_CAPTURE(BM_FclRaw, PlaneBox_collide, Pair::PlaneBox, false);
BENCHMARK_CAPTURE(BM_FclRaw, SphereSphere_collide, Pair::SphereSphere, false);
BENCHMARK_CAPTURE(BM_FclRaw, SphereCapsule_collide, Pair::SphereCapsule, false);
BENCHMARK_CAPTURE(BM_FclRaw, CapsuleCapsule_collide_MPR, Pair::CapsuleCapsule, false);
BENCHMARK_CAPTURE(BM_FclRaw, CapsuleCapsule_distance, Pair::CapsuleCapsule, true);
BENCHMARK_CAPTURE(BM_CollideFcl, PlaneSphere, Pair::PlaneSphere);
BENCHMARK_CAPTURE(BM_CollideFcl, PlaneCapsule, Pair::PlaneCapsule);
BENCHMARK_CAPTURE(BM_CollideFcl, PlaneBox, Pair::PlaneBox);
BENCHMARK_CAPTURE(BM_CollideFcl, SphereSphere, Pair::SphereSphere);
BENCHMARK_CAPTURE(BM_CollideFcl, SphereCapsule, Pair::SphereCapsule);
BENCHMARK_CAPTURE(BM_CollideFcl, CapsuleCapsule, Pair::CapsuleCapsule);

}  // namespace
}  // namespace mpyr::engine
