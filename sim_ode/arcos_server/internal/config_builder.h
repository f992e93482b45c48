// The simulated robot's configuration packet: its identity (serial number "SIM", which ARIA
// takes for a simulator), the P3-AT's accessories as simulated (16 sonars, two 5-segment bump
// rings, no gripper, gyro or charger), the server's SIP period and watchdog, and the motion
// limits in force (the current SETV/SETRV/SETA/SETRA values and their ceilings).
#pragma once

#include "services/arcos/config_packet.h"
#include "sim_ode/arcos_server/arcos_server.h"
#include "sim_ode/robot_port.h"

namespace pmesh::sim::internal {

arcos::ConfigPacket build_config(const ArcosServerConfig& server, const MotionSettings& motion);

}  // namespace pmesh::sim::internal
