// Reading a run's files with nlohmann::json: best.json's score (what a resumed run must beat),
// with clear errors for damaged files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "rl/run_loop.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::rl {
namespace {

std::string run_directory(const std::string& name) {
  const std::string dir = mpyr::testing::temp_path("mpyr_run_files_test", name);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RunFiles, BestScoreIsReadFromBestJson) {
  const std::string dir = run_directory("scored");
  EXPECT_EQ(best_score_so_far(dir), -INFINITY);  // no best.json yet
  // as run_loop writes it: the evaluation line with the score appended
  mpyr::testing::write_bytes(
      dir + "/best.json",
      "{\"iteration\": 40, \"total_env_steps\": 1310720, \"wall_s\": 91.3, \"eval_s\": 2.10, "
      "\"success_rate\": 0.8500, \"score\": -12.345678901234567}\n");
  EXPECT_EQ(best_score_so_far(dir), -12.345678901234567);
  mpyr::testing::write_bytes(dir + "/best.json", "{\"iteration\": 40, \"success_rate\": 0.85}\n");
  EXPECT_EQ(best_score_so_far(dir), -INFINITY);  // written before best.json held a score
}

TEST(RunFiles, DamagedBestJsonNamesTheFileAndWhatWasExpected) {
  const std::string dir = run_directory("damaged");
  mpyr::testing::write_bytes(dir + "/best.json",
                             "{\"iteration\": 40, \"score\": 1.5");  // cut short
  try {
    best_score_so_far(dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(dir + "/best.json: expected the run's best evaluation as one JSON "
                                  "object, found text that is not JSON (",
                            0),
              0u)
        << message;
  }
  mpyr::testing::write_bytes(dir + "/best.json", "{\"score\": \"high\"}\n");
  try {
    best_score_so_far(dir);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              dir + "/best.json: expected \"score\" to be a number, found \"high\"");
  }
}

}  // namespace
}  // namespace mpyr::rl
