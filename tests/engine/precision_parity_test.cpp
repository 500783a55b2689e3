// The float SIMD path and the double scalar path run the same kernel source: over a short horizon
// (before chaos amplifies rounding) they must agree to float precision, contacts included, and a
// lane's result must not depend on the other environments sharing its SIMD block.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/mjcf_loader.hpp"
#include "engine/pd_scenario.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

Model humanoid() { return load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"); }

TEST(PrecisionParity, FloatPathTracksDoublePathOverShortHorizon) {
  const Model model = humanoid();
  StepConfig config;
  Simulator<float> fast(model, config);
  Simulator<double> reference(model, config);
  const int envs = 32;
  auto sf = fast.make_state(envs);
  auto sd = reference.make_state(envs);
  PdScenario scenario;
  double worst_q = 0.0, worst_v = 0.0;
  int contacts_seen = 0;
  for (int step = 0; step < 12; ++step) {
    update_pd_targets(fast.model(), scenario, sf);
    update_pd_targets(reference.model(), scenario, sd);
    fast.step(sf);
    reference.step(sd);
    for (int e = 0; e < envs; ++e) {
      contacts_seen += sd.contact_count[e];
      for (int i = 0; i < model.nq; ++i) worst_q = std::max(worst_q, std::fabs(sf.q(i, e) - sd.q(i, e)));
      for (int i = 0; i < model.nv; ++i) worst_v = std::max(worst_v, std::fabs(sf.v(i, e) - sd.v(i, e)));
    }
  }
  std::printf("float vs double after 12 steps: max |dq| %.2e, max |dv| %.2e (contacts seen %d)\n", worst_q, worst_v,
              contacts_seen);
  EXPECT_GT(contacts_seen, 0);  // the horizon exercises the contact solver
  EXPECT_LT(worst_q, 1e-3);
  EXPECT_LT(worst_v, 5e-2);
}

// Env 0 shares its block with envs 1..15. Giving those a different history must leave env 0
// bit-identical: work skipped for a whole block is exactly zero for every lane.
TEST(BlockIndependence, LaneResultDoesNotDependOnItsBlockPeers) {
  const Model model = humanoid();
  StepConfig config;
  Simulator<float> sim(model, config);
  auto a = sim.make_state(16);
  auto b = sim.make_state(16);
  PdScenario scenario;
  PdScenario other = scenario;
  other.seed = 99;
  for (int step = 0; step < 200; ++step) {
    update_pd_targets(sim.model(), scenario, a);
    update_pd_targets(sim.model(), other, b);
    // lane 0 of b follows the same targets as lane 0 of a
    for (int u = 0; u < model.nu(); ++u) b.u(u, 0) = a.u(u, 0);
    sim.step(a);
    sim.step(b);
  }
  EXPECT_EQ(env_state_hash(a, 0), env_state_hash(b, 0));
  EXPECT_NE(env_state_hash(a, 1), env_state_hash(b, 1));
}

// Simulator::step(state, 4) runs each block through four steps in one parallel region: it must be
// bit-identical to four calls of step(state) when the targets stay fixed over the four steps.
TEST(FusedSubsteps, MatchSingleStepsBitForBit) {
  const Model model = humanoid();
  Simulator<float> sim(model, StepConfig{});
  auto a = sim.make_state(40);
  auto b = sim.make_state(40);
  PdScenario scenario;
  for (int control = 0; control < 40; ++control) {
    update_pd_targets(sim.model(), scenario, a);  // resamples: the step counters are multiples of 4
    update_pd_targets(sim.model(), scenario, b);
    for (int s = 0; s < 4; ++s) sim.step(a);
    sim.step(b, 4);
  }
  EXPECT_EQ(batch_state_hash(a), batch_state_hash(b));
  EXPECT_EQ(a.steps[0], 160u);
}

}  // namespace
}  // namespace mpyr::engine
