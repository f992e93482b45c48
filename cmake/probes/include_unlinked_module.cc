// Must not compile: this probe links only the ARCOS codec, so the simulator's headers are not on
// its include path. The module_graph_enforced test builds it and expects exactly that error.
#include "services/arcos/packet.h"
#include "sim_ode/world.h"
