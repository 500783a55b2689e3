// The commands' option plumbing on CLI11 (apps/cli.hpp): values in both forms, defaults, the
// project's error messages for bad values, unknown, repeated and valueless options and positional
// counts, the generated help, and the command line recorded for provenance.
#include "apps/cli.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mpyr::cli {
namespace {

// A command's options, as the commands declare theirs.
struct Options {
  long envs = 4;
  int offset = 0;
  double rate = 0.5, azimuth = -60.0;
  std::string precision = "float", label = "none";
  std::optional<std::string> out;
  std::vector<double> alphas = {0.0, 1.0};
  bool json = false, no_contacts = false;
  std::vector<std::string> files;
};

class CliTest : public ::testing::Test {
 protected:
  // Declares the options (with `min_files`..`max_files` positionals when max_files > 0).
  void declare(size_t min_files = 0, size_t max_files = 0) {
    add_int(app_, "envs", o_.envs, 1, 1 << 20, "envs stepped at once");
    add_int(app_, "offset", o_.offset, -100, 100, "an offset");
    add_number(app_, "rate", o_.rate, 0.0, 1.0, "a share");
    add_number(app_, "azimuth", o_.azimuth, -360.0, 360.0, "camera azimuth");
    add_choice(app_, "precision", o_.precision, {"float", "double"}, "the floating-point type");
    add_string(app_, "label", o_.label, "a label");
    add_optional(app_, "out", o_.out, "the file written", "FILE");
    add_numbers(app_, "alphas", o_.alphas, "blends");
    add_flag(app_, "json", o_.json, "print JSON");
    add_flag(
        app_, "no-contacts", [this] { o_.no_contacts = true; }, "no contacts");
    if (max_files > 0) add_positionals(app_, "FILE", o_.files, min_files, max_files, "inputs");
  }
  bool parse_words(const std::vector<std::string>& words) { return parse(app_, "demo", words); }
  // The UsageError message of parsing `words` ("" when they parse).
  std::string error_of(const std::vector<std::string>& words) {
    try {
      parse_words(words);
    } catch (const UsageError& error) {
      return error.what();
    }
    return "";
  }

  CLI::App app_{"a demo command", "mpyr demo"};
  Options o_;
};

TEST_F(CliTest, DefaultsStayWhenNothingIsGiven) {
  declare();
  EXPECT_FALSE(parse_words({}));
  EXPECT_EQ(o_.envs, 4);
  EXPECT_EQ(o_.rate, 0.5);
  EXPECT_EQ(o_.precision, "float");
  EXPECT_EQ(o_.label, "none");
  EXPECT_FALSE(o_.out.has_value());
  EXPECT_EQ(o_.alphas, (std::vector<double>{0.0, 1.0}));
  EXPECT_FALSE(o_.json);
  EXPECT_FALSE(o_.no_contacts);
}

TEST_F(CliTest, ValuesInBothForms) {
  declare();
  EXPECT_FALSE(parse_words({"--envs", "64", "--rate=0.25", "--precision", "double", "--label=a b",
                            "--out", "x.traj", "--alphas=0,0.5,1"}));
  EXPECT_EQ(o_.envs, 64);
  EXPECT_EQ(o_.rate, 0.25);
  EXPECT_EQ(o_.precision, "double");
  EXPECT_EQ(o_.label, "a b");
  EXPECT_EQ(o_.out, "x.traj");
  EXPECT_EQ(o_.alphas, (std::vector<double>{0.0, 0.5, 1.0}));
}

TEST_F(CliTest, IntegersAreBaseTen) {
  declare();
  EXPECT_FALSE(parse_words({"--envs", "010"}));
  EXPECT_EQ(o_.envs, 10);
}

TEST_F(CliTest, NegativeNumbersAreValues) {
  declare();
  EXPECT_FALSE(parse_words({"--offset", "-1", "--azimuth", "-30.5"}));
  EXPECT_EQ(o_.offset, -1);
  EXPECT_EQ(o_.azimuth, -30.5);
}

TEST_F(CliTest, NegativeNumbersAfterAnEqualsSign) {
  declare();
  EXPECT_FALSE(parse_words({"--offset=-7", "--azimuth=-1e2"}));
  EXPECT_EQ(o_.offset, -7);
  EXPECT_EQ(o_.azimuth, -100.0);
}

TEST_F(CliTest, AnEmptyValueIsAValue) {
  declare();
  EXPECT_FALSE(parse_words({"--label", ""}));
  EXPECT_EQ(o_.label, "");
}

TEST_F(CliTest, RangeErrorsNameTheOptionAndTheRange) {
  declare();
  EXPECT_EQ(error_of({"--envs", "0"}),
            "demo: option --envs expects an integer in [1, 1048576], got '0'");
  EXPECT_EQ(error_of({"--envs", "many"}),
            "demo: option --envs expects an integer in [1, 1048576], got 'many'");
  EXPECT_EQ(error_of({"--envs=1.5"}),
            "demo: option --envs expects an integer in [1, 1048576], got '1.5'");
  EXPECT_EQ(error_of({"--rate", "2"}), "demo: option --rate expects a number in [0, 1], got '2'");
  EXPECT_EQ(error_of({"--rate", "nan"}),
            "demo: option --rate expects a number in [0, 1], got 'nan'");
  EXPECT_EQ(error_of({"--alphas", "0,,1"}),
            "demo: option --alphas expects comma-separated numbers, got '' in '0,,1'");
}

TEST_F(CliTest, ChoiceErrorsListTheChoices) {
  declare();
  EXPECT_EQ(error_of({"--precision", "half"}),
            "demo: option --precision expects one of float|double, got 'half'");
}

TEST_F(CliTest, UnknownOptionsAreNamed) {
  declare();
  EXPECT_EQ(error_of({"--colour", "red"}), "demo: unknown option --colour");
  EXPECT_EQ(error_of({"--colour=red"}), "demo: unknown option --colour");
  EXPECT_EQ(error_of({"-x"}), "demo: unknown option -x");
  // an unknown option is reported before a bad value elsewhere
  EXPECT_EQ(error_of({"--envs", "0", "--colour"}), "demo: unknown option --colour");
}

TEST_F(CliTest, AnOptionGivenTwiceIsRefused) {
  declare();
  EXPECT_EQ(error_of({"--envs", "1", "--envs", "2"}), "demo: option --envs given twice");
  EXPECT_EQ(error_of({"--envs=1", "--envs", "1"}), "demo: option --envs given twice");
  EXPECT_EQ(error_of({"--json", "--json"}), "demo: option --json given twice");
  EXPECT_EQ(error_of({"--no-contacts", "--no-contacts"}), "demo: option --no-contacts given twice");
}

TEST_F(CliTest, AValueOptionWithoutItsValueIsRefused) {
  declare();
  EXPECT_EQ(error_of({"--out"}), "demo: option --out expects a value");
  EXPECT_EQ(error_of({"--out", "--envs", "3"}), "demo: option --out expects a value");
  EXPECT_EQ(error_of({"--envs="}), "demo: option --envs expects a value");
}

TEST_F(CliTest, FlagsTakeNoValue) {
  declare(0, 4);
  EXPECT_FALSE(parse_words({"--json", "--no-contacts"}));
  EXPECT_TRUE(o_.json);
  EXPECT_TRUE(o_.no_contacts);
  EXPECT_EQ(error_of({"--json=false"}), "demo: option --json takes no value");
}

TEST_F(CliTest, AWordAfterAFlagIsPositional) {
  declare(0, 4);
  EXPECT_FALSE(parse_words({"--json", "a.traj", "b.traj"}));
  EXPECT_TRUE(o_.json);
  EXPECT_EQ(o_.files, (std::vector<std::string>{"a.traj", "b.traj"}));
}

TEST_F(CliTest, PositionalsMayComeAnywhere) {
  declare(1, 3);
  EXPECT_FALSE(parse_words({"a", "--envs", "8", "b", "--json", "-1"}));
  EXPECT_EQ(o_.files, (std::vector<std::string>{"a", "b", "-1"}));
  EXPECT_EQ(o_.envs, 8);
}

TEST_F(CliTest, PositionalCountsAreChecked) {
  declare();
  EXPECT_EQ(error_of({"stray"}), "demo: expected 0 positional argument(s), got 1");
}

TEST_F(CliTest, TooFewPositionals) {
  declare(1, 1);
  EXPECT_EQ(error_of({"--json"}), "demo: expected 1 positional argument(s), got 0");
}

TEST_F(CliTest, TooManyPositionals) {
  declare(1, 3);
  EXPECT_EQ(error_of({"a", "b", "c", "d"}), "demo: expected 1 to 3 positional argument(s), got 4");
  // an unknown option comes first
  EXPECT_EQ(error_of({"a", "b", "c", "d", "--colour"}), "demo: unknown option --colour");
}

TEST_F(CliTest, OptionalPositional) {
  declare(0, 1);
  EXPECT_FALSE(parse_words({}));
  EXPECT_TRUE(o_.files.empty());
  EXPECT_EQ(error_of({"a", "b"}), "demo: expected 0 to 1 positional argument(s), got 2");
}

TEST_F(CliTest, HelpListsEveryOptionWithItsDefault) {
  declare(1, 3);
  EXPECT_TRUE(parse_words({"--help"}));
  const std::string text = help(app_);
  EXPECT_NE(text.find("a demo command"), std::string::npos) << text;
  EXPECT_NE(text.find("usage: mpyr demo [options] FILE..."), std::string::npos) << text;
  for (const char* name :
       {"--envs N", "--offset N", "--rate X", "--precision float|double", "--label TEXT",
        "--out FILE", "--alphas X,Y,...", "--json", "--no-contacts", "-h,--help"})
    EXPECT_NE(text.find(name), std::string::npos) << name << " missing from\n" << text;
  EXPECT_NE(text.find("envs stepped at once; an integer in [1, 1048576] (default: 4)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("the floating-point type (default: float)"), std::string::npos) << text;
  EXPECT_NE(text.find("blends (default: 0,1)"), std::string::npos) << text;
  EXPECT_EQ(usage(app_), "usage: mpyr demo [options] FILE...");
}

TEST_F(CliTest, ShortHelpAndHelpBeforeErrors) {
  declare();
  EXPECT_TRUE(parse_words({"-h"}));
  EXPECT_EQ(o_.envs, 4);
}

TEST_F(CliTest, DefaultTextReplacesTheShownDefault) {
  default_text(add_int(app_, "envs", o_.envs, 1, 64, "envs"), "the run's");
  EXPECT_TRUE(parse_words({"--help"}));
  EXPECT_NE(help(app_).find("envs; an integer in [1, 64] (default: the run's)"), std::string::npos)
      << help(app_);
}

TEST_F(CliTest, GivenTellsGivenFromDefaulted) {
  declare();
  EXPECT_FALSE(parse_words({"--envs", "4"}));
  Invocation call{"demo", {"--envs", "4"}, &app_};
  EXPECT_TRUE(call.given("envs"));
  EXPECT_FALSE(call.given("rate"));
}

TEST(CliParseWords, HasNoHelpFlag) {
  long envs = 1;
  const auto declare = [&](CLI::App& app) { add_int(app, "envs", envs, 1, 8, ""); };
  parse_words("VectorEnv", {"--envs", "3"}, declare);
  EXPECT_EQ(envs, 3);
  try {
    parse_words("VectorEnv", {"--help"}, declare);
    FAIL() << "--help parsed";
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "VectorEnv: unknown option --help");
  }
}

TEST(CliInvocation, CommandLineQuotesWordsThatNeedIt) {
  const Invocation call{"train pyramid",
                        {"--out", "runs/a b", "--label=it's", "", "--level", "2", "$HOME"}};
  EXPECT_EQ(call.command_line(),
            "mpyr train pyramid --out 'runs/a b' '--label=it's' '' --level 2 '$HOME'");
  EXPECT_EQ((Invocation{"version", {}}).command_line(), "mpyr version");
}

}  // namespace
}  // namespace mpyr::cli
