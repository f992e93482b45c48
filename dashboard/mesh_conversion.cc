#include "dashboard/mesh_conversion.h"

#include <string>

#include "idl/runtime/idl_fields.h"

namespace pmesh::dashboard {
namespace {

template <typename Out, typename In>
Out unknown(In raw) {
  return static_cast<Out>(static_cast<int>(raw));
}

}  // namespace

InputSource from_idl(pmesh_InputSource source) {
  switch (source) {
    case pmesh_SOURCE_NONE:
      return InputSource::None;
    case pmesh_SOURCE_SONAR:
      return InputSource::Sonar;
    case pmesh_SOURCE_STEREO:
      return InputSource::Stereo;
  }
  return unknown<InputSource>(source);
}

ControllerMode from_idl(pmesh_ControllerMode mode) {
  switch (mode) {
    case pmesh_MODE_NORMAL:
      return ControllerMode::Normal;
    case pmesh_MODE_DEGRADED:
      return ControllerMode::Degraded;
    case pmesh_MODE_STOPPED:
      return ControllerMode::Stopped;
    case pmesh_MODE_EMERGENCY:
      return ControllerMode::Emergency;
  }
  return unknown<ControllerMode>(mode);
}

LinkStatus from_idl(pmesh_LinkStatus link) {
  switch (link) {
    case pmesh_LINK_DISCONNECTED:
      return LinkStatus::Disconnected;
    case pmesh_LINK_CONNECTING:
      return LinkStatus::Connecting;
    case pmesh_LINK_CONNECTED:
      return LinkStatus::Connected;
    case pmesh_LINK_RECONNECTING:
      return LinkStatus::Reconnecting;
  }
  return unknown<LinkStatus>(link);
}

ServiceState from_idl(pmesh_ServiceState state) {
  switch (state) {
    case pmesh_SERVICE_STARTING:
      return ServiceState::Starting;
    case pmesh_SERVICE_RUNNING:
      return ServiceState::Running;
    case pmesh_SERVICE_DEGRADED:
      return ServiceState::Degraded;
    case pmesh_SERVICE_STOPPING:
      return ServiceState::Stopping;
    case pmesh_SERVICE_STOPPED:
      return ServiceState::Stopped;
  }
  return unknown<ServiceState>(state);
}

SonarScanSample from_idl(const pmesh_SonarScan& s) {
  SonarScanSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.min_range_m = s.min_range_m;
  out.max_range_m = s.max_range_m;
  for (const pmesh_SonarReading& r : elements_of(s.readings))
    out.readings.push_back({r.index, r.range_m, r.echo, r.heading_rad});
  return out;
}

StereoObstacleSample from_idl(const pmesh_StereoObstacle& s) {
  StereoObstacleSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.obstacle = s.obstacle;
  out.front_distance_m = s.front_distance_m;
  out.disparity_px = s.disparity_px;
  out.contour_points = s.contour_points;
  out.matched_points = s.matched_points;
  out.processing_time_s = s.processing_time_s;
  return out;
}

ControllerTraceSample from_idl(const pmesh_ControllerTrace& s) {
  ControllerTraceSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.left_front_m = s.left_front_m;
  out.right_front_m = s.right_front_m;
  out.front_m = s.front_m;
  out.left_front_source = from_idl(s.left_front_source);
  out.right_front_source = from_idl(s.right_front_source);
  out.front_source = from_idl(s.front_source);
  out.fuzzy_left_mps = s.fuzzy_left_mps;
  out.fuzzy_right_mps = s.fuzzy_right_mps;
  out.left_mps = s.left_mps;
  out.right_mps = s.right_mps;
  out.mode = from_idl(s.mode);
  out.reason = std::string(text_of(s.reason));
  out.inference_time_s = s.inference_time_s;
  return out;
}

WheelCommandSample from_idl(const pmesh_WheelCommand& s) {
  WheelCommandSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.left_mps = s.left_mps;
  out.right_mps = s.right_mps;
  out.source = std::string(text_of(s.source));
  return out;
}

RobotStateSample from_idl(const pmesh_RobotState& s) {
  RobotStateSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.link = from_idl(s.link);
  out.x_m = s.x_m;
  out.y_m = s.y_m;
  out.theta_rad = s.theta_rad;
  out.v_left_mps = s.v_left_mps;
  out.v_right_mps = s.v_right_mps;
  out.v_mps = s.v_mps;
  out.omega_radps = s.omega_radps;
  out.battery_v = s.battery_v;
  out.stalled_left = s.stalled_left;
  out.stalled_right = s.stalled_right;
  out.motors_enabled = s.motors_enabled;
  out.sonar_enabled = s.sonar_enabled;
  out.command_timeout = s.command_timeout;
  out.commanded_left_mps = s.commanded_left_mps;
  out.commanded_right_mps = s.commanded_right_mps;
  out.commands_clamped = s.commands_clamped;
  out.commands_rejected = s.commands_rejected;
  out.bad_packets = s.bad_packets;
  out.sips_received = s.sips_received;
  out.reconnects = s.reconnects;
  return out;
}

SimTruthSample from_idl(const pmesh_SimTruth& s) {
  SimTruthSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.sim_time_s = s.sim_time_s;
  out.x_m = s.x_m;
  out.y_m = s.y_m;
  out.theta_rad = s.theta_rad;
  out.v_mps = s.v_mps;
  out.omega_radps = s.omega_radps;
  out.clearance_m = s.clearance_m;
  out.distance_travelled_m = s.distance_travelled_m;
  out.collision_count = s.collision_count;
  out.in_contact = s.in_contact;
  out.front_obstacle = s.front_obstacle;
  out.front_distance_m = s.front_distance_m;
  return out;
}

ServiceStatusSample from_idl(const pmesh_ServiceStatus& s) {
  ServiceStatusSample out;
  out.robot = std::string(text_of(s.robot));
  out.seq = s.seq;
  out.stamp_ns = s.stamp_ns;
  out.service = std::string(text_of(s.service));
  out.host = std::string(text_of(s.host));
  out.version = std::string(text_of(s.version));
  out.message = std::string(text_of(s.message));
  out.pid = s.pid;
  out.state = from_idl(s.state);
  out.uptime_s = s.uptime_s;
  return out;
}

}  // namespace pmesh::dashboard
