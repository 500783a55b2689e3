// The tracking and task envs keep the 30 Hz control step whatever --dt: a finer physics step takes
// more physics steps per control step, and a step that does not divide 1/30 s is refused.
#include <gtest/gtest.h>

#include "apps/teacher_setup.hpp"

namespace mpyr::apps {
namespace {

TeacherOptions with_dt(double dt) {
  TeacherOptions options;
  options.engine.config.timestep = dt;
  return options;
}

TEST(TrackingEnvConfig, KeepsThirtyHertzControlAtEveryWholeFractionStep) {
  for (const int per_second : {120, 240, 480, 30}) {
    const rl::HumanoidEnvConfig config = tracking_env_config(with_dt(1.0 / per_second), 8);
    EXPECT_EQ(config.substeps, per_second / 30) << "dt 1/" << per_second;
    EXPECT_NEAR(config.control_dt(), 1.0 / 30.0, 1e-12) << "dt 1/" << per_second;
    EXPECT_EQ(config.num_envs, 8);
  }
}

TEST(TrackingEnvConfig, RefusesAStepThatDoesNotDivideTheControlStep) {
  try {
    tracking_env_config(with_dt(0.01), 8);
    FAIL() << "dt 0.01 s was accepted";
  } catch (const cli::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("--dt 0.01"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("whole fraction"), std::string::npos) << error.what();
  }
  EXPECT_THROW(tracking_env_config(with_dt(0.05), 8),
               cli::UsageError);  // longer than a control step
}

}  // namespace
}  // namespace mpyr::apps
