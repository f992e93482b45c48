// JSON that would hang or crash a tool: nesting deep enough to overflow the stack when printed,
// and long values quoted whole in error messages. Both are bounded before parsing.
#include "idl/json/json_limits.h"

#include <gtest/gtest.h>

#include "idl/json/topic_json.h"

namespace pmesh::json {
namespace {

TEST(JsonLimits, DepthCountsBracketsOutsideStrings) {
  EXPECT_EQ(json_nesting_depth("{}"), 1u);
  EXPECT_EQ(json_nesting_depth(R"({"a": [1, {"b": [2]}]})"), 4u);
  EXPECT_EQ(json_nesting_depth(R"({"a": "[[[[[[\"[[["})"), 1u);
  EXPECT_EQ(json_nesting_depth("42"), 0u);
}

TEST(JsonLimits, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  try {
    parse_json_text(deep);
    FAIL() << "parsed";
  } catch (const JsonError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nested deeper than 64 levels"), std::string::npos) << what;
    EXPECT_LT(what.size(), 200u) << "the message quotes a short excerpt only";
  }
  // An unterminated one too: the scan stops at the limit.
  EXPECT_THROW(parse_json_text(std::string(1000000, '{')), JsonError);
}

TEST(JsonLimits, NestingWithinTheLimitParses) {
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_NO_THROW(parse_json_text(ok));
}

TEST(JsonLimits, MalformedJsonQuotesAShortExcerpt) {
  const std::string text = "{\"left_mps\": \"" + std::string(100000, 'x');  // never closed
  try {
    parse_json_text(text);
    FAIL() << "parsed";
  } catch (const JsonError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
  }
}

TEST(JsonLimits, AWrongTypeQuotesAShortDescription) {
  std::string many;
  for (int i = 0; i < 5000; ++i)
    many += i == 0 ? "1" : ", 1";
  const auto j = parse_json_text(R"({"left_mps": [)" + many + "]}");
  try {
    (void)sample_from_json<pmesh_WheelCommand>(j);
    FAIL() << "decoded";
  } catch (const JsonError& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
  }
  const auto s = parse_json_text(R"({"source": ")" + std::string(10000, 'y') + "\"}");
  try {
    (void)sample_from_json<pmesh_WheelCommand>(s);
    FAIL() << "decoded";
  } catch (const JsonError& e) {
    EXPECT_LT(std::string(e.what()).size(), 200u) << e.what();
  }
}

TEST(JsonLimits, ANumberTooLargeForADoubleIsAJsonError) {
  // Found by the fuzzer: nlohmann reports it as out_of_range, which escaped as "failed".
  EXPECT_THROW(parse_json_text(R"({"right_mps": -1e38446744073709551615})"), JsonError);
}

TEST(JsonLimits, ExcerptIsShortAndOnOneLine) {
  EXPECT_EQ(excerpt("ab\ncd", 0, 40), "ab cd");
  EXPECT_EQ(excerpt(std::string(100, 'z'), 0, 5), "zzzzz...");
  EXPECT_EQ(excerpt("abc", 10, 5), "");
}

}  // namespace
}  // namespace pmesh::json
