// Loading rule bases: the shipped one works, broken ones fail with an error naming file and line.
#include "services/fuzzy_controller/fuzzy_engine.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "services/fuzzy_controller/evaluation_report.h"

namespace pmesh::fuzzy {
namespace {

std::string shipped_text() {
  std::ifstream in(PMESH_FUZZY_DEFAULT_RULES);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped rule base with the first occurrence of `from` replaced by `to`.
std::string broken(const std::string& from, const std::string& to) {
  std::string text = shipped_text();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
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

std::string load_error(const std::string& text) {
  try {
    FuzzyEngine::from_text(text, "broken.fll");
  } catch (const RuleBaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "the broken rule base loaded";
  return {};
}

TEST(FuzzyEngine, ShippedRuleBaseLoadsAndIsReady) {
  FuzzyEngine engine = FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES);
  EXPECT_TRUE(engine.ready());
  EXPECT_EQ(engine.name(), "pioneer_avoid");
  EXPECT_EQ(engine.rule_count(), 27u);  // 3 x 3 x 3: every combination of terms has a rule
  EXPECT_DOUBLE_EQ(engine.input_min(), 0.0);
  EXPECT_DOUBLE_EQ(engine.input_max(), 3.0);
  const EngineResult r = engine.evaluate({3, 3, 3});
  EXPECT_EQ(r.rules.size(), 27u);
  EXPECT_NE(r.rules[0].rule.find("if front is far"), std::string::npos);
}

TEST(FuzzyEngine, MissingFileIsNamed) {
  try {
    FuzzyEngine::from_file("/nonexistent/rules.fll");
    FAIL();
  } catch (const RuleBaseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rules.fll"), std::string::npos) << e.what();
  }
}

TEST(FuzzyEngine, UnknownTermTypeNamesFileAndLine) {
  const std::string text =
      broken("term: medium Triangle 0.250 0.600 0.950", "term: medium Triangel 0.25 0.6 0.95");
  const std::string error = load_error(text);
  EXPECT_NE(error.find("broken.fll:" + std::to_string(line_of(text, "Triangel")) + " "),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("Triangel"), std::string::npos) << error;
}

TEST(FuzzyEngine, MalformedRangeNamesFileAndLine) {
  const std::string text = broken("range: -0.300 0.450", "range: -0.300");
  const std::string error = load_error(text);
  EXPECT_NE(error.find("broken.fll:" + std::to_string(line_of(text, "range: -0.300")) + " "),
            std::string::npos)
      << error;
}

TEST(FuzzyEngine, UnknownDefuzzifierNamesFileAndLine) {
  const std::string text = broken("defuzzifier: Centroid 1000", "defuzzifier: Centroyd 1000");
  const std::string error = load_error(text);
  EXPECT_NE(error.find("broken.fll:" + std::to_string(line_of(text, "Centroyd")) + " "),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("Centroyd"), std::string::npos) << error;
}

TEST(FuzzyEngine, RuleWithUnknownTermNamesTheRuleAndLine) {
  const std::string text = broken("left_wheel is cruise and right_wheel is cruise",
                                  "left_wheel is cruise and right_wheel is warp");
  const std::string error = load_error(text);
  EXPECT_NE(error.find("broken.fll:" + std::to_string(line_of(text, "is warp")) + ":"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("warp"), std::string::npos) << error;
}

TEST(FuzzyEngine, RuleWithoutThenIsRejected) {
  const std::string text = broken("right_front is far then left_wheel is cruise",
                                  "right_front is far left_wheel is cruise");
  const std::string error = load_error(text);
  EXPECT_NE(error.find("then"), std::string::npos) << error;
  EXPECT_NE(error.find("broken.fll:" + std::to_string(line_of(text, "is far left_wheel")) + ":"),
            std::string::npos)
      << error;
}

TEST(FuzzyEngine, MissingVariableIsNamed) {
  const std::string text = broken("InputVariable: front\n", "InputVariable: frontal\n");
  const std::string error = load_error(text);
  EXPECT_NE(error.find("broken.fll"), std::string::npos) << error;
  // Either the rules mentioning 'front' fail or the variable is reported missing; both name it.
  EXPECT_NE(error.find("front"), std::string::npos) << error;
}

TEST(FuzzyEngine, GarbageIsRejectedAtLineOne) {
  const std::string error = load_error("this is not a rule base\n");
  EXPECT_NE(error.find("broken.fll:1 "), std::string::npos) << error;
}

TEST(FuzzyEngine, EmptyRuleBaseIsRejected) {
  const std::string error = load_error("Engine: empty\n");
  EXPECT_NE(error.find("broken.fll"), std::string::npos) << error;
}

TEST(FuzzyEngine, EvaluationReportListsOnlyFiredRules) {
  FuzzyEngine engine = FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES);
  const EngineInputs in{3, 3, 3};
  const std::string report = format_evaluation(engine, in, engine.evaluate(in));
  EXPECT_NE(report.find("left_wheel +0.3500"), std::string::npos) << report;
  EXPECT_NE(report.find("1.000  if front is far and left_front is far and right_front is far"),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("front is near"), std::string::npos) << report;
}

}  // namespace
}  // namespace pmesh::fuzzy
