// Contact capacity follows the scene: a near-limp humanoid lying on the floor touches it (and
// itself) with more contacts than the 16 slots an env used to have. None is dropped, the floor
// carries the body's weight, results do not depend on which envs share a lane block or on the
// thread count, and the contact record survives a checkpoint round trip bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/contact_report.hpp"
#include "engine/mjcf_loader.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

Model humanoid() { return load_mjcf(std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml"); }

// The bundled humanoid with its plane floor replaced by a box 20 cm thick (top face at z = 0), so
// every ground contact runs through FCL's box kernels.
Model box_floor_humanoid() {
  const std::string path = std::string(MPYR_SOURCE_DIR) + "/assets/smpl_humanoid.xml";
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  const std::string plane = "size=\"100 100 .2\" type=\"plane\"";
  const size_t at = xml.find(plane);
  if (at == std::string::npos) throw std::runtime_error(path + ": its plane floor was not found");
  xml.replace(at, plane.size(), "size=\"5 5 0.1\" type=\"box\"");
  const std::string origin = "name=\"floor\" pos=\"0 0 0\"";
  const size_t pos = xml.find(origin);
  if (pos == std::string::npos) throw std::runtime_error(path + ": the floor's pos was not found");
  xml.replace(pos, origin.size(), "name=\"floor\" pos=\"0 0 -0.1\"");
  return load_mjcf_string(xml, "smpl_humanoid.xml with a box floor");
}

// PD gains at 2 %: the body goes nearly limp and lies flat, every limb on the floor.
StepConfig limp(int max_contacts = 0) {
  StepConfig config;
  config.gain_scale = 0.02;
  config.max_contacts = max_contacts;
  return config;
}

// Env e lies on its back: the model's rest orientation stands the body up by turning it 90
// degrees about x, so the identity orientation lays it along y, face up. Dropped from 20 cm,
// turned by a small yaw per env so that envs differ; PD targets stay at the rest pose.
template <class Real>
void lay_down(const Model& model, BatchState<Real>& state, int env) {
  state.reset_env(model, env);
  const double yaw = 0.05 * env;
  const double q[4] = {std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)};  // w, x, y, z
  state.q(2, env) = static_cast<Real>(0.2);
  for (int k = 0; k < 4; ++k) state.q(3 + k, env) = static_cast<Real>(q[k]);
}

template <class Real>
int most_contacts(const BatchState<Real>& state) {
  int most = 0;
  for (int e = 0; e < state.num_envs; ++e)
    most = std::max(most, static_cast<int>(state.contact_count[e]));
  return most;
}
template <class Real>
long overflow(const BatchState<Real>& state) {
  long n = 0;
  for (int e = 0; e < state.num_envs; ++e) n += state.contact_overflow[e];
  return n;
}

// The scenario needs more than 16 slots: capped at 16 (the engine before), candidates are dropped.
TEST(ContactCapacity, ALyingHumanoidOverflowsSixteenSlots) {
  Simulator<float> sim(humanoid(), limp(16));
  auto state = sim.make_state(16);
  for (int e = 0; e < 16; ++e) lay_down(sim.model(), state, e);
  sim.step(state, 240);
  EXPECT_EQ(most_contacts(state), 16);
  EXPECT_GT(overflow(state), 0);
}

// Settles 2.5 s, then over half a second: no candidate dropped, and the floor's normal forces
// hold the weight (the floor is horizontal, so the normals are vertical).
template <class Real>
void keeps_every_contact_and_carries_the_weight(const Model& model, int at_least,
                                                double tolerance) {
  Simulator<Real> sim(model, limp());
  const int envs = 16;
  auto state = sim.make_state(envs);
  for (int e = 0; e < envs; ++e) lay_down(sim.model(), state, e);
  sim.step(state, 300);
  std::vector<double> forces;
  double worst = 0.0;
  int most = 0;
  const double weight = sim.model().total_mass() * std::fabs(sim.model().gravity[2]);
  for (int n = 0; n < 60; ++n) {
    sim.step(state, 1);
    most = std::max(most, most_contacts(state));
    body_contact_forces(sim.model(), sim.collision_plan(), state, forces);
    for (int e = 0; e < envs; ++e) worst = std::max(worst, std::fabs(forces[e] / weight - 1.0));
  }
  EXPECT_GE(most, at_least);
  EXPECT_EQ(overflow(state), 0);
  EXPECT_LT(worst, tolerance) << "floor force / weight, worst env and step";
  EXPECT_EQ(state.flagged_count(), 0);
}
TEST(ContactCapacity, KeepsEveryContactAndCarriesTheWeightFloat) {
  keeps_every_contact_and_carries_the_weight<float>(humanoid(), 17, 0.01);
}
TEST(ContactCapacity, KeepsEveryContactAndCarriesTheWeightDouble) {
  keeps_every_contact_and_carries_the_weight<double>(humanoid(), 17, 0.01);
}
// On a box floor FCL gives one contact per capsule (the plane kernel two), so the body rocks on
// fewer contacts and the balance holds to 7 % only (docs/physics.md).
TEST(ContactCapacity, KeepsEveryContactOnABoxFloor) {
  keeps_every_contact_and_carries_the_weight<float>(box_floor_humanoid(), 8, 0.1);
}

// A lying env's trajectory is the same whether its block peers have many contacts or none (they
// fall from 2 m), whatever the batch and the thread count: the slots its block grows for them
// are exact zeros for it.
TEST(ContactCapacity, AnEnvsTrajectoryDoesNotDependOnItsBlockPeersContacts) {
  const Model model = humanoid();
  auto run = [&](int envs, int lying_every, int threads) {
    Simulator<float> sim(model, limp());
    auto state = sim.make_state(envs);
    for (int e = 0; e < envs; ++e) {
      if (e % lying_every == 0)
        lay_down(sim.model(), state, e);
      else
        state.q(2, e) = 2.0f;
    }
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    sim.step(state, 150);
    omp_set_num_threads(before);
    return state;
  };
  const auto alone = run(1, 1, 1);       // env 0 with padding lanes only
  const auto mixed = run(40, 4, 2);      // envs 0, 4, 8 ... lie; the others are in the air
  const auto all_lying = run(40, 1, 1);  // every env lies
  EXPECT_GT(most_contacts(all_lying), 16);
  EXPECT_EQ(env_state_hash(alone, 0), env_state_hash(mixed, 0));
  EXPECT_EQ(env_state_hash(alone, 0), env_state_hash(all_lying, 0));
  for (int e : {4, 16, 36})
    EXPECT_EQ(env_state_hash(mixed, e), env_state_hash(all_lying, e)) << "env " << e;
}

// export_contacts / import_contacts (what env checkpoints store) carry the warm start exactly:
// a state rebuilt from its exported record continues bit for bit, and one rebuilt without it
// (a cold start) does not, so the record is what carries the continuation.
TEST(ContactCapacity, TheContactRecordSurvivesExportAndImport) {
  Simulator<float> sim(humanoid(), limp());
  auto state = sim.make_state(20);
  for (int e = 0; e < 20; ++e) lay_down(sim.model(), state, e);
  sim.step(state, 200);
  ASSERT_GT(state.contact_slots_max(), 16);
  std::vector<float> id, impulse;
  state.export_contacts(id, impulse);
  auto rebuilt = [&](bool with_record) {
    auto copy = sim.make_state(20);
    copy.qpos = state.qpos;
    copy.qvel = state.qvel;
    copy.target = state.target;
    if (with_record) copy.import_contacts(static_cast<int>(id.size() / copy.stride), id, impulse);
    return copy;
  };
  auto imported = rebuilt(true), cold = rebuilt(false);
  sim.step(state, 30);
  sim.step(imported, 30);
  sim.step(cold, 30);
  EXPECT_EQ(batch_state_hash(state), batch_state_hash(imported));
  EXPECT_NE(batch_state_hash(state), batch_state_hash(cold));
  EXPECT_THROW(imported.import_contacts(3, id, impulse), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::engine
