#include "services/fuzzy_controller/internal/fll_diagnostics.h"

#include <fl/Headers.h>

#include <memory>
#include <sstream>
#include <vector>

namespace pmesh::fuzzy::internal {
namespace {

bool imports(const std::string& text) {
  try {
    fl::FllImporter importer;
    std::unique_ptr<fl::Engine> engine(importer.fromString(text));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::optional<FllProblem> locate_fll_problem(const std::string& fll) {
  std::vector<std::string> lines;
  std::istringstream in(fll);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  // Rule files are a few hundred lines at most, and this runs only on the error path.
  std::string prefix;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    prefix += lines[i];
    prefix += '\n';
    const std::string t = trimmed(lines[i]);
    if (t.empty() || t.front() == '#') continue;
    if (!imports(prefix)) return FllProblem{static_cast<int>(i + 1), t};
  }
  return std::nullopt;
}

int line_containing(const std::string& fll, const std::string& text) {
  std::istringstream in(fll);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string code = line.substr(0, line.find('#'));
    if (code.find(text) != std::string::npos) return number;
  }
  return 0;
}

}  // namespace pmesh::fuzzy::internal
