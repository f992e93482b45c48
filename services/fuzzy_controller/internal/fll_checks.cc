#include "services/fuzzy_controller/internal/fll_checks.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "services/fuzzy_controller/fuzzy_engine.h"

namespace pmesh::fuzzy::internal {
namespace {

// Each line's code (comment removed, leading blanks trimmed, one trailing blank added so that
// "term: near " does not match "term: nearer").
std::vector<std::string> code_lines(const std::string& fll) {
  std::vector<std::string> lines;
  std::istringstream in(fll);
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    const auto start = line.find_first_not_of(" \t");
    lines.push_back(start == std::string::npos ? std::string() : line.substr(start) + " ");
  }
  return lines;
}

// The 1-based line at or after `from` whose code starts with `prefix`; 0 if none.
int find_line(const std::vector<std::string>& lines, const std::string& prefix, int from) {
  for (int i = std::max(from, 1); i <= static_cast<int>(lines.size()); ++i)
    if (lines[i - 1].rfind(prefix, 0) == 0) return i;
  return 0;
}

class Checker {
 public:
  Checker(const std::string& fll, const std::string& origin)
      : lines_(code_lines(fll)), origin_(origin) {}

  void variable(const fl::Variable& v, const char* kind) {
    const int at = find_line(lines_, std::string(kind) + ": " + v.getName() + " ", 1);
    const int range_line = find_line(lines_, "range:", at);
    const double lo = v.getMinimum(), hi = v.getMaximum();
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      fail(range_line, std::string(kind) + " '" + v.getName() + "': range " + fl::Op::str(lo) +
                           " " + fl::Op::str(hi) +
                           " must be two finite numbers, the first below the second");
    }
    for (std::size_t t = 0; t < v.numberOfTerms(); ++t)
      term(*v.getTerm(t), v.getName(), at);
  }

 private:
  void term(const fl::Term& term, const std::string& variable, int variable_line) {
    const int line = find_line(lines_, "term: " + term.getName() + " ", variable_line);
    const std::string what = "term '" + term.getName() + "' of '" + variable + "'";
    const std::string cls = term.className();
    const std::size_t corners = cls == "Triangle" ? 3 : cls == "Trapezoid" ? 4 : 0;
    std::vector<double> values;
    std::istringstream params(term.parameters());
    for (std::string token; params >> token;) {
      // Only the numeric parameters: Function and Linear terms carry other text too.
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0') continue;
      if (std::isnan(v)) fail(line, what + ": parameter '" + token + "' is not a number");
      // An infinite outer corner is a shoulder ("far Triangle 0.7 1.2 inf"); anywhere else an
      // infinity makes the membership NaN.
      const std::size_t i = values.size();
      const bool shoulder = corners > 0 && ((i == 0 && v < 0) || (i + 1 == corners && v > 0));
      if (std::isinf(v) && !shoulder)
        fail(line, what + ": parameter '" + token + "' must be finite here");
      values.push_back(v);
    }
    for (std::size_t i = 1; i < corners && i < values.size(); ++i) {
      if (values[i] < values[i - 1])
        fail(line, what + ": the " + cls + "'s corners must not decrease");
    }
  }

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw RuleBaseError((line > 0 ? origin_ + ":" + std::to_string(line) : origin_) + ": " + what);
  }

  std::vector<std::string> lines_;
  const std::string& origin_;
};

}  // namespace

void check_fll_numbers(const fl::Engine& engine, const std::string& fll,
                       const std::string& origin) {
  Checker checker(fll, origin);
  for (std::size_t i = 0; i < engine.numberOfInputVariables(); ++i)
    checker.variable(*engine.getInputVariable(i), "InputVariable");
  for (std::size_t i = 0; i < engine.numberOfOutputVariables(); ++i)
    checker.variable(*engine.getOutputVariable(i), "OutputVariable");
}

}  // namespace pmesh::fuzzy::internal
