// Distillation config (TOML): every key kind read, the writer's round trip, the committed
// exports' level<L>.config.txt (the old key = value format) still read, and errors that name the
// file, line and key.
#include "pyramid/distill_config.hpp"

#include <gtest/gtest.h>

#include <string>

#include "rl/ppo_config.hpp"

namespace mpyr::pyramid {
namespace {

TEST(DistillConfig, ReadsTomlAndRoundTrips) {
  const DistillConfig c = parse_distill_config(
      "level = 2\nprofile = \"compact\"  # the CPU sizes\nencoder_hidden = [64]\ngoal_offsets = "
      "[5]\n"
      "lr = \"cosine:1e-3:5e-5:1600\"\nkl_weight = 0.02\nmatmul_precision = \"bf16\"\nhorizon = "
      "30\nminibatch_size = 960\n",
      "level2.toml", defaults_for(2));
  EXPECT_EQ(c.level, 2);
  EXPECT_EQ(c.profile, "compact");
  EXPECT_EQ(c.encoder_hidden, (std::vector<int>{64}));
  EXPECT_EQ(c.goal_offsets, (std::vector<int>{5}));
  EXPECT_EQ(c.lr.kind, nn::Schedule::Kind::Cosine);
  EXPECT_EQ(c.kl_weight.value(100), 0.02);
  EXPECT_EQ(c.matmul_precision, nn::MatmulPrecision::BF16);
  const std::string text = to_string(c);
  EXPECT_NE(text.find("\nprofile = \"compact\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nencoder_hidden = [64]\n"), std::string::npos) << text;
  EXPECT_EQ(to_string(parse_distill_config(text, "<round trip>")), text);
}

TEST(DistillConfig, ReadsTheCommittedExportsOldConfigText) {
  const DistillConfig c = load_distill_config(std::string(MPYR_SOURCE_DIR) +
                                              "/assets/models/pyramid_v1/level2.config.txt");
  EXPECT_EQ(c.level, 2);
  EXPECT_EQ(c.profile, "compact");
  EXPECT_EQ(c.encoder_hidden, (std::vector<int>{512, 256}));
  EXPECT_EQ(c.goal_offsets, (std::vector<int>{5}));
  EXPECT_EQ(c.lr.kind, nn::Schedule::Kind::Cosine);
  EXPECT_EQ(c.matmul_precision, nn::MatmulPrecision::F32);
}

TEST(DistillConfig, ErrorsNameFileLineAndKey) {
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_distill_config(text, "bad.toml");
    } catch (const rl::ConfigError& error) {
      return error.what();
    }
    return "<no error>";
  };
  EXPECT_EQ(error_of("level = 1\nprofile = \"huge\"\n").rfind("bad.toml:2: profile: ", 0), 0u);
  EXPECT_EQ(error_of("level = 4\n"), "bad.toml:1: level: expected a level in [1, 3], got 4");
  EXPECT_EQ(error_of("\nprofile = compact\n").rfind("bad.toml:2: ", 0), 0u);
  EXPECT_EQ(error_of("horizon = 7\n"),
            "bad.toml: minibatch_size: 16384 is not a multiple of horizon 7 (minibatches hold "
            "whole env sequences)");
}

}  // namespace
}  // namespace mpyr::pyramid
