// A raw, non-blocking pseudo-terminal: the simulator offers its ARCOS server on one, so that the
// bridge's serial link can be tested without hardware.
#pragma once

#include <string>

#include "idl/posix/unique_fd.h"

namespace pmesh::posix {

struct PseudoTerminal {
  UniqueFd master;
  std::string slave_path;  // e.g. /dev/pts/7
};

// Opens a pty master (raw, non-blocking), its slave symlinked at `link` when not empty; throws
// std::runtime_error starting with `what` and naming the step that failed.
PseudoTerminal open_pseudo_terminal(const std::string& link, const std::string& what);

}  // namespace pmesh::posix
