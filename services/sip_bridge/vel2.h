// Vel2: wheel speeds in m/s to the argument of the ARCOS VEL2 command. Each wheel becomes a
// signed byte in Vel2Divisor units (20 mm/s on a P3-AT), rounded to nearest, left in the high
// byte and right in the low byte, the 16-bit word sent as a signed integer argument (as ARIA's
// com2Bytes does). Speeds beyond the robot's limit or the byte's range are clamped, never
// wrapped, and the result says so.
#pragma once

#include <cstdint>

#include "services/sip_bridge/robot_parameters.h"

namespace pmesh::sip_bridge {

struct Vel2 {
  int8_t left_units = 0;  // Vel2Divisor units
  int8_t right_units = 0;
  bool clamped = false;  // either wheel was beyond the limits
  double left_mps = 0;   // what the robot is asked for, after rounding and clamping
  double right_mps = 0;

  // The VEL2 command's integer argument (arcos::vel2_argument: left high, right low).
  int argument() const;
};

// Packs finite wheel speeds (callers reject NaN and infinities before this).
Vel2 pack_vel2(double left_mps, double right_mps, const RobotParameters& params);

}  // namespace pmesh::sip_bridge
