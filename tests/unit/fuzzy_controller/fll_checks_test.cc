// Rule-base numbers fuzzylite accepts but that make no sense: a reversed or infinite range, NaN
// corners, corners out of order. Each is refused naming the file and the line; so is a rule
// base that is not a regular file (a device never ends).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "services/fuzzy_controller/fuzzy_engine.h"

namespace pmesh::fuzzy {
namespace {

std::string shipped_with(const std::string& from, const std::string& to) {
  std::ifstream in(PMESH_FUZZY_DEFAULT_RULES);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find(needle) != std::string::npos && line.find('#') == std::string::npos) return n;
  }
  return 0;
}

std::string error_of(const std::string& text) {
  try {
    FuzzyEngine::from_text(text, "r.fll");
  } catch (const RuleBaseError& e) {
    return e.what();
  }
  return {};
}

TEST(FllChecks, TheShippedRuleBaseWithItsInfiniteShouldersPasses) {
  EXPECT_NO_THROW(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES));
}

TEST(FllChecks, AReversedRangeIsRefusedNamingItsLine) {
  const std::string text = shipped_with("range: 0.000 3.000", "range: 3.000 0.000");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("r.fll:" + std::to_string(line_of(text, "range: 3.000 0.000")) +
                   ": InputVariable 'left_front': range"),
            std::string::npos)
      << e;
}

TEST(FllChecks, AnInfiniteRangeIsRefused) {
  EXPECT_NE(error_of(shipped_with("range: 0.000 3.000", "range: 0.000 inf")).find("range"),
            std::string::npos);
}

TEST(FllChecks, NanCornersAreRefusedNamingTheLineAndTheTerm) {
  const std::string text = shipped_with("term: medium Triangle 0.250 0.600 0.950",
                                        "term: medium Triangle 0.250 nan 0.950");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("r.fll:" + std::to_string(line_of(text, "0.250 nan 0.950")) +
                   ": term 'medium' of 'left_front'"),
            std::string::npos)
      << e;
}

TEST(FllChecks, AnInfiniteInnerCornerIsRefused) {
  const std::string e = error_of(
      shipped_with("term: far Triangle 0.700 1.200 inf", "term: far Triangle 0.700 inf inf"));
  EXPECT_NE(e.find("must be finite"), std::string::npos) << e;
}

TEST(FllChecks, CornersOutOfOrderAreRefused) {
  const std::string e = error_of(shipped_with("term: medium Triangle 0.250 0.600 0.950",
                                              "term: medium Triangle 0.950 0.600 0.250"));
  EXPECT_NE(e.find("corners must not decrease"), std::string::npos) << e;
}

TEST(FllChecks, ARuleBaseThatNeverEndsIsRefused) {
  try {
    FuzzyEngine::from_file("/dev/zero");
    FAIL() << "/dev/zero loaded";
  } catch (const RuleBaseError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pmesh::fuzzy
