// Finding where an FLL text goes wrong. fuzzylite's importer reports what is wrong but not on
// which line, so the line is found by importing ever longer prefixes of the text: the first
// prefix that fails ends at the offending line.
#pragma once

#include <optional>
#include <string>

namespace pmesh::fuzzy::internal {

struct FllProblem {
  int line = 0;      // 1-based
  std::string text;  // the line itself, trimmed
};

// The first line at which importing `fll` fails, or nullopt when no prefix fails on its own.
std::optional<FllProblem> locate_fll_problem(const std::string& fll);

// The 1-based number of the first line of `fll` containing `text` (outside comments), 0 if none.
int line_containing(const std::string& fll, const std::string& text);

}  // namespace pmesh::fuzzy::internal
