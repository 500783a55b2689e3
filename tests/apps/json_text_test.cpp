// json_string (nlohmann::json underneath): what the commands' hand-assembled JSON documents put
// between quotes.
#include "apps/json_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mpyr::apps {
namespace {

TEST(JsonText, QuotesAndEscapesStrings) {
  EXPECT_EQ(json_string("plain"), "\"plain\"");
  EXPECT_EQ(json_string("say \"hi\" \\ now"), "\"say \\\"hi\\\" \\\\ now\"");
  EXPECT_EQ(json_string("a\nb\tc\rd"), "\"a\\nb\\tc\\rd\"");
  EXPECT_EQ(json_string(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(json_string("mpyr train teacher --out runs/a --config configs/teacher.toml"),
            "\"mpyr train teacher --out runs/a --config configs/teacher.toml\"");
  EXPECT_EQ(json_string("caf\xc3\xa9"), "\"caf\xc3\xa9\"");              // UTF-8 passes through
  EXPECT_EQ(json_string("bad \xff byte"), "\"bad \xef\xbf\xbd byte\"");  // invalid UTF-8: U+FFFD
}

}  // namespace
}  // namespace mpyr::apps
