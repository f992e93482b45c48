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

// A turn on the spot towards a heading `error_rad` away (left positive) at up to turn_mps a wheel,
// slower within 0.5 rad of it (down to min_fraction of turn_mps): a turn at full speed overshoots
// by a fifth of a radian.
DriveCommand turn_on_the_spot(double error_rad, double turn_mps, double min_fraction,
                              std::string why);

}  // namespace pmesh::fuzzy
