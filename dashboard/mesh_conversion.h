// The dashboard's one place where topic types become its own sample types (mesh_samples.h): one
// function per topic type and one per enum. Part of the DDS adapter (pmesh_dashboard_dds); the
// model and the widgets never include it.
#pragma once

#include "ControllerTrace.h"
#include "RobotState.h"
#include "ServiceStatus.h"
#include "SimTruth.h"
#include "SonarScan.h"
#include "StereoObstacle.h"
#include "WheelCommand.h"
#include "dashboard/mesh_samples.h"

namespace pmesh::dashboard {

// An enum value this build does not know (a newer peer's) stays out of range, and the widgets
// show it as unknown.
InputSource from_idl(pmesh_InputSource source);
ControllerMode from_idl(pmesh_ControllerMode mode);
LinkStatus from_idl(pmesh_LinkStatus link);
ServiceState from_idl(pmesh_ServiceState state);

SonarScanSample from_idl(const pmesh_SonarScan& s);
StereoObstacleSample from_idl(const pmesh_StereoObstacle& s);
ControllerTraceSample from_idl(const pmesh_ControllerTrace& s);
WheelCommandSample from_idl(const pmesh_WheelCommand& s);
RobotStateSample from_idl(const pmesh_RobotState& s);
SimTruthSample from_idl(const pmesh_SimTruth& s);
ServiceStatusSample from_idl(const pmesh_ServiceStatus& s);

}  // namespace pmesh::dashboard
