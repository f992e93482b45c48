#include "sim_ode/arcos_server/arcos_summary.h"

#include "services/arcos/command.h"

namespace pmesh::sim {

std::string arcos_summary(const ArcosServerStats& s) {
  std::string line = "arcos: " + std::to_string(s.commands) + " commands, " +
                     std::to_string(s.config_packets) + " CONFIG replies, " +
                     std::to_string(s.malformed_commands) + " malformed, " +
                     std::to_string(s.unknown_commands) + " ignored";
  if (s.ignored.empty()) return line + "; every command simulated";
  line += "; not simulated:";
  for (const auto& [number, count] : s.ignored) {
    // Appended piece by piece: g++ 12 warns (-Wrestrict, wrongly) on a chain of string operator+.
    line += ' ';
    line += arcos::command_name(number);
    line += " (";
    line += std::to_string(number);
    line += ") x";
    line += std::to_string(count);
  }
  return line;
}

}  // namespace pmesh::sim
