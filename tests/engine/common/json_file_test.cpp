#include "engine/common/json_file.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

InputError ParseError(const std::string& text) {
  try {
    ParseJson(text, "f.json");
  } catch (const InputError& e) {
    return e;
  }
  return InputError("", 0, 0, "", "no error");
}

std::string Nested(int depth) {
  return std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']');
}

TEST(JsonFileTest, NestingIsLimitedTo64LevelsAndTheTooDeepValueLocated) {
  EXPECT_NO_THROW(ParseJson(Nested(kMaxJsonDepth), "f.json"));
  const InputError e = ParseError("{\"a\":\n  " + Nested(kMaxJsonDepth));  // the object is level 1
  EXPECT_EQ(e.file(), "f.json");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_EQ(e.column(), 3u + kMaxJsonDepth - 1);  // the 64th '[' is the 65th level
  EXPECT_THAT(e.field(), ::testing::StartsWith("a[0][0]"));
  EXPECT_THAT(e.what(), HasSubstr("nested deeper than 64 levels"));
}

TEST(JsonFileTest, HundredThousandLevelsAreRefusedWithoutExhaustingTheStack) {
  // ~200 KB, the issue's file: it used to crash whatever printed the value.
  const InputError e = ParseError(Nested(100'000));
  EXPECT_EQ(e.line(), 1u);
  EXPECT_EQ(e.column(), 65u);
  EXPECT_LE(e.field().size(), 3 * kMaxQuotedChars);
}

TEST(JsonFileTest, NumberOverflowIsALocatedErrorWithTheField) {
  const InputError e = ParseError("{\"model\": {\"window_s\": 0.45,\n \"threshold\": [1, -1e400]}}");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_EQ(e.column(), 19u);  // the number's first character
  EXPECT_EQ(e.field(), "model.threshold[1]");
  EXPECT_THAT(e.what(), HasSubstr("-1e400 is out of the range of a double"));
  EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("json.exception")));
}

TEST(JsonFileTest, SyntaxErrorsGiveLineColumnAndAShortenedToken) {
  const InputError e = ParseError("{\n  \"name\": ]\n}\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_EQ(e.column(), 11u);
  EXPECT_EQ(e.field(), "name");
  EXPECT_THAT(e.what(), HasSubstr("invalid JSON"));
  // A 10 MB string that never ends: nlohmann's message would quote it whole.
  const InputError big = ParseError("{\"name\": \"" + std::string(10'000'000, 'x'));
  EXPECT_THAT(big.what(), HasSubstr("…"));
  EXPECT_LT(std::string(big.what()).size(), 500u);
}

TEST(JsonFileTest, QuoteJsonShortensLargeValuesAndKeepsSmallOnes) {
  EXPECT_EQ(QuoteJson(json::parse(R"({"a":[1,2.5,"x"],"b":null})")), R"({"a":[1,2.5,"x"],"b":null})");
  json big = json::array();
  for (int i = 0; i < 1'000'000; ++i) big.push_back(i);
  const std::string q = QuoteJson(big);
  EXPECT_LE(q.size(), kMaxQuotedChars + std::string("…").size());
  EXPECT_EQ(q.rfind("[0,1,2,3", 0), 0u);
  const std::string long_string = QuoteJson(std::string(10'000, 'y'));
  EXPECT_LE(long_string.size(), kMaxQuotedChars + std::string("…").size());
  EXPECT_EQ(long_string.rfind("\"yyyy", 0), 0u);
}

TEST(JsonFileTest, IntegersNeverWrap) {
  EXPECT_EQ(JsonInteger(json::parse("1")), 1);
  EXPECT_EQ(JsonInteger(json::parse("-3")), -3);
  EXPECT_EQ(JsonInteger(json::parse("4294967297")), 4294967297LL);  // was read as int: 1
  EXPECT_EQ(JsonInteger(json::parse("9223372036854775807")), 9223372036854775807LL);
  EXPECT_EQ(JsonInteger(json::parse("18446744073709551615")), std::nullopt);
  EXPECT_EQ(JsonInteger(json::parse("1.0")), std::nullopt);
  EXPECT_EQ(JsonInteger(json::parse("\"1\"")), std::nullopt);
}

TEST(JsonFileTest, ParsesLikeNlohmann) {
  const std::string text = R"({"b": [1, -2, 3.5e2, true, null, "s\u00e9"], "a": {"x": {}}, "a2": [], "b": 7})";
  EXPECT_EQ(ParseJson(text, "f.json"), json::parse(text));  // a repeated key keeps the last value
}

}  // namespace
}  // namespace intentscope
