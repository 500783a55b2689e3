// Contact forces read from the batch state's contact record against statics: boxes at rest on
// the floor and on each other carry exactly the weight above them (their accelerations are zero,
// the floor is horizontal, friction is tangential), per body and per body pair.
#include "engine/contact_report.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/mjcf_loader.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

// Two boxes stacked on the floor, the upper one lighter and offset so the contacts are not
// symmetric; bodies: 0 world, 1 lower, 2 upper.
const char* kStackXml = R"(
<mujoco model="stack">
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <body name="lower" pos="0 0 0.1">
      <freejoint name="lower"/>
      <geom name="lower" type="box" size="0.3 0.2 0.1" density="800"/>
    </body>
    <body name="upper" pos="0.05 0.02 0.26">
      <freejoint name="upper"/>
      <geom name="upper" type="box" size="0.15 0.1 0.06" density="500"/>
    </body>
  </worldbody>
</mujoco>)";

template <class Real>
void check_stack_forces(double relative_tolerance) {
  Simulator<Real> sim(load_mjcf_string(kStackXml, "stack.xml"), StepConfig{});
  const Model& model = sim.model();
  auto state = sim.make_state(3);
  for (int n = 0; n < 360; ++n) sim.step(state);  // 3 s: both boxes at rest
  const double g = std::fabs(model.gravity[2]);
  const double lower_weight = model.body_mass[1] * g, upper_weight = model.body_mass[2] * g;
  ASSERT_GT(lower_weight, upper_weight);
  std::vector<double> body;
  body_contact_forces(model, sim.collision_plan(), state, body);
  ASSERT_EQ(body.size(), static_cast<size_t>(model.nbody() * state.num_envs));
  std::vector<double> floor_lower(3), lower_upper(3), floor_upper(3);
  pair_contact_forces(model, sim.collision_plan(), state, 0, 1, floor_lower);
  pair_contact_forces(model, sim.collision_plan(), state, 2, 1, lower_upper);  // either order
  pair_contact_forces(model, sim.collision_plan(), state, 0, 2, floor_upper);
  for (int e = 0; e < state.num_envs; ++e) {
    SCOPED_TRACE(e);
    ASSERT_FALSE(state.flagged[e]);
    const double total = lower_weight + upper_weight;
    EXPECT_NEAR(floor_lower[e], total, relative_tolerance * total);
    EXPECT_NEAR(lower_upper[e], upper_weight, relative_tolerance * upper_weight);
    EXPECT_EQ(floor_upper[e], 0.0);
    // per body: the floor carries everything, the lower box both contacts, the upper its own
    EXPECT_NEAR(body[0 * 3 + e], total, relative_tolerance * total);
    EXPECT_NEAR(body[1 * 3 + e], total + upper_weight, relative_tolerance * total);
    EXPECT_NEAR(body[2 * 3 + e], upper_weight, relative_tolerance * upper_weight);
  }
}

TEST(ContactReport, StackedBoxesAtRestCarryTheWeightAboveThemDouble) {
  check_stack_forces<double>(1e-6);
}

TEST(ContactReport, StackedBoxesAtRestCarryTheWeightAboveThemFloat) {
  check_stack_forces<float>(1e-3);
}

TEST(ContactReport, NoContactsNoForces) {
  Simulator<float> sim(load_mjcf_string(kStackXml, "stack.xml"), StepConfig{});
  auto state = sim.make_state(2);
  for (int e = 0; e < 2; ++e) {
    state.q(2, e) = 5.0f;  // both boxes high above the floor and apart
    state.q(9, e) = 8.0f;
  }
  sim.step(state);
  std::vector<double> body;
  body_contact_forces(sim.model(), sim.collision_plan(), state, body);
  for (const double f : body) EXPECT_EQ(f, 0.0);
}

TEST(ContactReport, RefusesAnIdOfNoPair) {
  Simulator<float> sim(load_mjcf_string(kStackXml, "stack.xml"), StepConfig{});
  const int ids = static_cast<int>(sim.collision_plan().pairs.size()) * kCandidatesPerPair;
  EXPECT_NO_THROW(contact_bodies(sim.model(), sim.collision_plan(), ids - 1));
  EXPECT_THROW(contact_bodies(sim.model(), sim.collision_plan(), ids), std::out_of_range);
  EXPECT_THROW(contact_bodies(sim.model(), sim.collision_plan(), -1), std::out_of_range);
}

}  // namespace
}  // namespace mpyr::engine
