// PPO config (TOML): defaults from the paper/PHC, parsing of every key kind, round trip, errors
// that name the file, line and key, old key = value files refused or (stored copies) read.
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
      "actor_lr = \"linear:3e-4:0:100\"\n"
      "actor_hidden = [256, 128]\n"
      "seed = 42\n",
      "run.toml");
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
  // TOML types: arrays, quoted schedules and names, a constant schedule as a bare number
  const std::string text = to_string(c);
  for (const char* line : {"\ncritic_hidden = [32, 16]\n", "\ncritic_lr = \"cosine:", "\nmatmul_precision = \"bf16\"\n",
                           "\nactor_lr = 2.0000000000000002e-05\n", "\nclip_value = false\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
}

// A run directory written before the configs became TOML holds config.txt in the old format.
TEST(PpoConfig, ReadsTheOldFormatOfStoredRunFiles) {
  const std::string old_text =
      "gamma = 0.98\nactor_hidden = 256,128\ncritic_hidden = 64\nactor_lr = linear:0:3.0000000000000001e-05:50\n"
      "matmul_precision = bf16\nclip_value = true\n";
  const PpoConfig c = parse_ppo_config(old_text, "runs/old/config.txt");
  EXPECT_EQ(c.gamma, 0.98);
  EXPECT_EQ(c.actor_hidden, (std::vector<int>{256, 128}));
  EXPECT_EQ(c.critic_hidden, (std::vector<int>{64}));
  EXPECT_EQ(c.actor_lr.kind, nn::Schedule::Kind::Linear);
  EXPECT_EQ(c.matmul_precision, nn::MatmulPrecision::BF16);
  EXPECT_TRUE(c.loss.clip_value);
  // The same text under any other name is refused, saying how to convert it.
  try {
    parse_ppo_config(old_text, "mine.toml");
    FAIL() << "old text read as TOML";
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("mine.toml:2: ", 0), 0u) << message;
    EXPECT_NE(message.find("(if this is an old key = value config, not TOML: convert it with `python3 scripts/cfg_to_toml.py "
                           "mine.toml > NEW.toml`"),
              std::string::npos)
        << message;
  }
  // The old format's errors keep their line in a stored file.
  try {
    parse_ppo_config("gamma = 0.98\nhorizon = 3x\n", "runs/old/config.txt");
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()), "runs/old/config.txt:2: horizon: expected an integer, got \"3x\"");
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_ppo_config(text, "bad.toml");
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "<no error>";
}

TEST(PpoConfig, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("gamma = 0.9\nhorizon = \"3x\"\n"), "bad.toml:2: horizon: expected an integer, got \"3x\"");
  EXPECT_EQ(error_of("horizon = 3.5\n"), "bad.toml:1: horizon: expected an integer, got 3.5");
  EXPECT_EQ(error_of("\n\ngamma = 1.5\n"), "bad.toml:3: gamma: expected a discount in [0, 1], got 1.5");
  EXPECT_EQ(error_of("epochs = 0\n"), "bad.toml:1: epochs: expected a positive integer, got 0");
  EXPECT_EQ(error_of("clip_value = \"yes\"\n"), "bad.toml:1: clip_value: expected true or false, got \"yes\"");
  // TOML syntax, a key set twice among it: toml++'s description at the line
  EXPECT_EQ(error_of("gamma = 0.9\ngamma = 0.8\n"),
            "bad.toml:2: Error while parsing key-value pair: cannot redefine existing floating-point 'gamma'");
  // (3x reads as an old-format string, so the message adds how to convert an old config)
  EXPECT_EQ(error_of("gamma = 0.9\nhorizon = 3x\n").rfind("bad.toml:2: Error while parsing decimal integer: expected digit, saw 'x' (", 0),
            0u);
  EXPECT_EQ(error_of("just words\n").rfind("bad.toml:1: ", 0), 0u);
  // with TOML's quotes or brackets elsewhere it is a TOML file with a mistake: no conversion advice
  EXPECT_EQ(error_of("matmul_precision = \"f32\"\nhorizon = 3x\n"),
            "bad.toml:2: Error while parsing decimal integer: expected digit, saw 'x'");
  EXPECT_EQ(error_of("[ppo]\ngamma = 0.9\n"),
            "bad.toml:1: ppo: expected a number, a string, a boolean or an array, found a table (configs are flat: no "
            "[sections] or dotted keys)");
  EXPECT_EQ(error_of("actor_hidden = [64, 0]\n"), "bad.toml:1: actor_hidden: expected sizes > 0 such as [256, 256], got [64, 0]");
  EXPECT_EQ(error_of("actor_hidden = \"64,64\"\n"),
            "bad.toml:1: actor_hidden: expected an array of sizes such as [256, 256], got \"64,64\"");
  EXPECT_NE(error_of("actor_lr = \"fast\"\n").find("bad.toml:1: actor_lr: "), std::string::npos);
  EXPECT_EQ(error_of("matmul_precision = \"fp16\"\n"), "bad.toml:1: matmul_precision: expected f32 or bf16, got \"fp16\"");
  EXPECT_EQ(error_of("matmul_precision = 16\n"), "bad.toml:1: matmul_precision: expected a quoted string, got 16");
  const std::string unknown = error_of("gama = 0.9\n");
  EXPECT_EQ(unknown.rfind("bad.toml:1: gama: unknown key (known: ", 0), 0u) << unknown;
}

TEST(PpoConfig, LoadsAFileAndReportsAMissingOne) {
  const std::string path = mpyr::testing::temp_path("mpyr_ppo_config_test", "run.toml");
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

TEST(PpoConfig, RefusesAnOldCfgFileSayingHowToConvertIt) {
  const std::string path = mpyr::testing::temp_path("mpyr_ppo_config_test", "old.cfg");
  std::ofstream(path) << "epochs = 3\n";  // valid TOML too: refused by its name
  try {
    load_ppo_config(path);
    FAIL() << "an old .cfg was read";
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(path + ": an old key = value config (.cfg); configs are TOML files now", 0), 0u) << message;
    const std::string stem = path.substr(0, path.size() - 4);
    EXPECT_NE(message.find("python3 scripts/cfg_to_toml.py " + path + " > " + stem + ".toml"), std::string::npos) << message;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mpyr::rl
