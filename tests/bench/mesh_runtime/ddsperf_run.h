// DdsperfRun: Cyclone's own ping-pong measurement (ddsperf ping + ddsperf pong, two processes)
// on the same loopback configuration and domain rules as the mesh, for comparison.
#pragma once

#include <optional>
#include <string>

namespace pmesh::bench {

struct DdsperfFigure {
  double p50_us = 0;  // round trip, as ddsperf reports it
  double p99_us = 0;
  long count = 0;  // round trips in the interval the figure is from
};

// Runs `ddsperf pong <mode>` and `ddsperf ping size <bytes> <mode>` for about `seconds` on
// `domain` with the Cyclone config file `config_xml`; both processes are started and killed here.
// `mode` is "listener" (ddsperf's default: the answer is sent from Cyclone's receive thread) or
// "waitset" (a thread of its own wakes up for each sample, as the mesh's readers do). The figure of
// ddsperf's last full one-second interval, or nullopt (with `error` set) when it printed none.
std::optional<DdsperfFigure> run_ddsperf(const std::string& ddsperf, const std::string& config_xml,
                                         int domain, int bytes, const std::string& mode,
                                         int seconds, std::string& error);

}  // namespace pmesh::bench
