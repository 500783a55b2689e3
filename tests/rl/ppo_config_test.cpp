// PPO config: defaults from the paper/PHC, parsing of every key kind, round trip, and errors that
// name the file, line and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "rl/ppo_config.hpp"
#include "tests/support/temp_files.hpp"

namespace mpyr::rl {
namespace {

TEST(PpoConfig, DefaultsFollowThePaperAndPhc) {
  const PpoConfig c;
  EXPECT_EQ(c.gamma, 0.99);
  EXPECT_EQ(c.lambda, 0.95);
  EXPECT_EQ(c.horizon, 32);
  EXPECT_EQ(c.epochs, 6);
  EXPECT_EQ(c.loss.clip_ratio, 0.2);
  EXPECT_EQ(c.max_grad_norm, 50.0);
  EXPECT_EQ(c.obs_clip, 5.0f);
  EXPECT_EQ(c.actor_lr.value(0), 2e-5);
  EXPECT_EQ(c.log_std, -2.9);
  EXPECT_EQ(c.actor_hidden, (std::vector<int>{2048, 1024, 512}));
}

TEST(PpoConfig, ParsesKeysAndKeepsDefaultsForTheRest) {
  const PpoConfig c = parse_ppo_config(
      "# downstream run\n"
      "gamma = 0.98\n"
      "  minibatch_size=1024   # paper's downstream batch\n"
      "\n"
      "clip_value = true\n"
      "actor_lr = linear:3e-4:0:100\n"
      "actor_hidden = 256, 128\n"
      "seed = 42\n",
      "run.cfg");
  EXPECT_EQ(c.gamma, 0.98);
  EXPECT_EQ(c.minibatch_size, 1024);
  EXPECT_TRUE(c.loss.clip_value);
  EXPECT_NEAR(c.actor_lr.value(50), 1.5e-4, 1e-12);
  EXPECT_EQ(c.actor_hidden, (std::vector<int>{256, 128}));
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.lambda, 0.95);
  EXPECT_EQ(c.critic_hidden, (std::vector<int>{2048, 1024, 512}));
}

TEST(PpoConfig, RoundTripsThroughText) {
  PpoConfig c;
  c.gamma = 0.97;
  c.loss.value_coef = 1.25;
  c.critic_hidden = {32, 16};
  c.critic_lr = nn::Schedule::cosine(1e-3, 1e-5, 10);
  c.imitation_coef = nn::Schedule::linear(1.0, 0.0, 150);
  c.matmul_precision = nn::MatmulPrecision::BF16;
  const PpoConfig back = parse_ppo_config(to_string(c), "<round trip>");
  EXPECT_EQ(to_string(back), to_string(c));
  EXPECT_EQ(back.gamma, 0.97);
  EXPECT_EQ(back.matmul_precision, nn::MatmulPrecision::BF16);
  EXPECT_EQ(back.imitation_coef.value(75), 0.5);
  // numbers are written in their shortest exact form
  EXPECT_EQ(to_string(c).rfind("gamma = 0.97\nlambda = 0.95\n", 0), 0u) << to_string(c);
  EXPECT_EQ(back.critic_hidden, (std::vector<int>{32, 16}));
}

std::string error_of(const std::string& text) {
  try {
    parse_ppo_config(text, "bad.cfg");
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "<no error>";
}

TEST(PpoConfig, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("gamma = 0.9\nhorizon = 3x\n"), "bad.cfg:2: horizon: expected an integer, got \"3x\"");
  EXPECT_EQ(error_of("\n\ngamma = 1.5\n"), "bad.cfg:3: gamma: expected a discount in [0, 1], got 1.5");
  EXPECT_EQ(error_of("epochs = 0\n"), "bad.cfg:1: epochs: expected a positive integer, got 0");
  EXPECT_EQ(error_of("clip_value = yes\n"), "bad.cfg:1: clip_value: expected true or false, got \"yes\"");
  EXPECT_EQ(error_of("gamma = 0.9\ngamma = 0.8\n"), "bad.cfg:2: gamma: set twice");
  EXPECT_EQ(error_of("just words\n"), "bad.cfg:1: expected \"key = value\", got \"just words\"");
  EXPECT_NE(error_of("actor_hidden = 64,,64\n").find("bad.cfg:1: actor_hidden: "), std::string::npos);
  EXPECT_NE(error_of("actor_lr = fast\n").find("bad.cfg:1: actor_lr: "), std::string::npos);
  EXPECT_EQ(error_of("matmul_precision = fp16\n"), "bad.cfg:1: matmul_precision: expected f32 or bf16, got \"fp16\"");
  const std::string unknown = error_of("gama = 0.9\n");
  EXPECT_EQ(unknown.rfind("bad.cfg:1: gama: unknown key (known: ", 0), 0u) << unknown;
}

TEST(PpoConfig, LoadsAFileAndReportsAMissingOne) {
  const std::string path = mpyr::testing::temp_path("mpyr_ppo_config_test", "run.cfg");
  std::ofstream(path) << "epochs = 3\nlog_std = -1.0\n";
  const PpoConfig c = load_ppo_config(path);
  EXPECT_EQ(c.epochs, 3);
  EXPECT_EQ(c.log_std, -1.0);
  std::remove(path.c_str());
  try {
    load_ppo_config(path);
    FAIL() << "no error for a missing file";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), path + ":0: cannot open the file");
  }
}

}  // namespace
}  // namespace mpyr::rl
