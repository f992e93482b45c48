// The ARCOS server's account of a run, one line for the simulator's exit log: commands handled,
// malformed, and every command it does not simulate, by name, with how often it came.
#pragma once

#include <string>

#include "sim_ode/arcos_server/arcos_server.h"

namespace pmesh::sim {

// e.g. "arcos: 1520 commands, 3 CONFIG replies, 0 malformed; not simulated: IOREQUEST (40) x2"
std::string arcos_summary(const ArcosServerStats& stats);

}  // namespace pmesh::sim
