// MJCF attributes the loader accepts have their effect, or are refused (docs/mjcf.md): condim 1
// is a frictionless contact (a box slides on), condim 3 has sliding friction (it stops), condim 4
// and 6 are refused; an <option timestep> that differs from the step config's is refused by the
// simulator instead of silently overwritten.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/mjcf_loader.hpp"
#include "engine/step.hpp"

namespace mpyr::engine {
namespace {

const int kSingleThread = [] {
  omp_set_num_threads(1);
  return 1;
}();

std::string sliding_box(int condim) {
  return R"(<mujoco><worldbody><geom name="floor" type="plane" size="10 10 0.1" condim=")" +
         std::to_string(condim) + R"("/>
    <body name="box" pos="0 0 0.1"><freejoint/>
      <geom type="box" size="0.1 0.1 0.1" density="500" condim=")" +
         std::to_string(condim) + R"(" friction="0.8"/></body></worldbody></mujoco>)";
}

// Horizontal speed of a box launched along x at 2 m/s on the floor, after 0.5 s.
double speed_after_sliding(int condim) {
  Simulator<double> sim(load_mjcf_string(sliding_box(condim), "slide.xml"), StepConfig{});
  auto state = sim.make_state(1);
  for (int n = 0; n < 30; ++n) sim.step(state);  // settle on the floor
  state.v(0, 0) = 2.0;
  for (int n = 0; n < 60; ++n) sim.step(state);
  return std::hypot(state.v(0, 0), state.v(1, 0));
}

TEST(MjcfSemantics, Condim1IsFrictionlessCondim3HasSlidingFriction) {
  const double frictionless = speed_after_sliding(1), with_friction = speed_after_sliding(3);
  EXPECT_NEAR(frictionless, 2.0, 1e-3);
  // mu g t = 0.8 * 9.81 * 0.5 > 2: friction stops the box within the half second
  EXPECT_LT(with_friction, 0.05);
}

TEST(MjcfSemantics, Condim4And6AreRefused) {
  for (const int condim : {4, 6}) {
    try {
      load_mjcf_string(sliding_box(condim), "slide.xml");
      ADD_FAILURE() << "condim " << condim << " was accepted";
    } catch (const MjcfError& error) {
      EXPECT_NE(std::string(error.what()).find("is not simulated"), std::string::npos) << error.what();
    }
  }
}

TEST(MjcfSemantics, AFileTimestepOtherThanTheStepConfigsIsRefused) {
  const std::string xml = R"(<mujoco><option timestep="0.005"/><worldbody>
      <body name="ball"><freejoint/><geom type="sphere" size="0.1"/></body></worldbody></mujoco>)";
  const Model model = load_mjcf_string(xml, "ball.xml");
  EXPECT_TRUE(model.timestep_from_file);
  try {
    Simulator<float> sim(model, StepConfig{});
    ADD_FAILURE() << "a 1/120 s step config ran a file that says 0.005 s";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("ball.xml: <option timestep="), std::string::npos) << error.what();
  }
  StepConfig matching;
  matching.timestep = 0.005;
  EXPECT_NO_THROW(Simulator<float>(model, matching));
  // a file without the option takes the step config's
  const Model plain = load_mjcf_string(sliding_box(3), "slide.xml");
  EXPECT_FALSE(plain.timestep_from_file);
  EXPECT_NO_THROW(Simulator<float>(plain, matching));
}

}  // namespace
}  // namespace mpyr::engine
