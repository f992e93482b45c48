// DriveCommand: the wheel speeds one of goal mode's behaviours (the crossing guard, the door pass)
// asks for at a step, and why. The core applies the emergency stop before it and the turn
// clearance after it, as to the rule base's output. No DDS.
#pragma once

#include <string>

namespace pmesh::fuzzy {

struct DriveCommand {
  double left_mps = 0;
  double right_mps = 0;
  std::string reason;
};

}  // namespace pmesh::fuzzy
