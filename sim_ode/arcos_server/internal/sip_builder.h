// Turns the robot's telemetry (mm, mm/s, radians) into a standard SIP in robot units, as a
// P3-AT's microcontroller reports it: x and y in 1/DistConvFactor mm with a 15-bit wrap, the
// heading in 4096ths of a turn, velocities in mm/s, the sonars that fired.
#pragma once

#include "services/arcos/p3at.h"
#include "services/arcos/packet.h"
#include "services/arcos/sip.h"
#include "sim_ode/robot_port.h"

namespace pmesh::sim::internal {

struct SipUnits {
  double dist_conv_factor = arcos::p3at::kDistConvFactor;
};

arcos::StandardSip build_sip(const RobotTelemetry& t, const SipUnits& units);

}  // namespace pmesh::sim::internal
