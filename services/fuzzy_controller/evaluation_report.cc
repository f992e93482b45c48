#include "services/fuzzy_controller/evaluation_report.h"

#include <cstdio>

namespace pmesh::fuzzy {

std::string format_evaluation(const FuzzyEngine& engine, const EngineInputs& inputs,
                              const EngineResult& result) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line, "rule base   %s (%s), %zu rules\n", engine.name().c_str(),
                engine.origin().c_str(), engine.rule_count());
  out += line;
  std::snprintf(line, sizeof line,
                "inputs      left_front %.3f m  right_front %.3f m  front %.3f m\n",
                inputs.left_front_m, inputs.right_front_m, inputs.front_m);
  out += line;
  std::snprintf(line, sizeof line, "outputs     left_wheel %+.4f m/s  right_wheel %+.4f m/s\n",
                result.left_mps, result.right_mps);
  out += line;
  out += "fired rules (degree > 0):\n";
  int fired = 0;
  for (const auto& rule : result.rules) {
    if (!(rule.degree > 0)) continue;
    std::snprintf(line, sizeof line, "  %.3f  ", rule.degree);
    out += line;
    out += rule.rule;
    out += '\n';
    ++fired;
  }
  if (fired == 0) out += "  (none: the outputs are the variables' defaults)\n";
  return out;
}

}  // namespace pmesh::fuzzy
