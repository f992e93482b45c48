// The bridge's one place where its own types meet the topic types: SonarScanData and
// RobotStateData to SonarScan and RobotState, LinkStatus to the IDL enum, a WheelCommand to a
// WheelRequest. Linked by the DDS adapter only (pmesh_sip_bridge), never by the core.
#pragma once

#include <vector>

#include "RobotState.h"
#include "SonarScan.h"
#include "WheelCommand.h"
#include "services/sip_bridge/bridge_types.h"
#include "services/sip_bridge/command_gate.h"
#include "services/sip_bridge/session.h"

namespace pmesh::sip_bridge {

pmesh_LinkStatus to_idl(LinkStatus s);

// `out` borrows `readings` (resized here, reused between calls: no allocation per SIP) until the
// next call; robot and seq are left for the writer to stamp.
void to_idl(const SonarScanData& scan, std::vector<pmesh_SonarReading>& readings,
            pmesh_SonarScan& out);

pmesh_RobotState to_idl(const RobotStateData& state);

WheelRequest from_idl(const pmesh_WheelCommand& command);

}  // namespace pmesh::sip_bridge
