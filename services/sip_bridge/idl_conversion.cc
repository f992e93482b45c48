#include "services/sip_bridge/idl_conversion.h"

namespace pmesh::sip_bridge {

pmesh_LinkStatus to_idl(LinkStatus s) {
  switch (s) {
    case LinkStatus::Disconnected:
      return pmesh_LINK_DISCONNECTED;
    case LinkStatus::Connecting:
      return pmesh_LINK_CONNECTING;
    case LinkStatus::Connected:
      return pmesh_LINK_CONNECTED;
    case LinkStatus::Reconnecting:
      return pmesh_LINK_RECONNECTING;
  }
  return pmesh_LINK_DISCONNECTED;
}

void to_idl(const SonarScanData& scan, std::vector<pmesh_SonarReading>& readings,
            pmesh_SonarScan& out) {
  out = pmesh_SonarScan{};
  out.stamp_ns = scan.stamp_ns;
  out.min_range_m = scan.min_range_m;
  out.max_range_m = scan.max_range_m;
  out.beam_width_rad = scan.beam_width_rad;
  readings.resize(scan.readings.size());
  for (std::size_t i = 0; i < readings.size(); ++i) {
    const SonarReadingData& in = scan.readings[i];
    pmesh_SonarReading& r = readings[i];
    r.index = static_cast<uint8_t>(in.index);
    r.range_m = in.range_m;
    r.echo = in.echo;
    r.age_s = in.age_s;
    r.x_m = in.x_m;
    r.y_m = in.y_m;
    r.heading_rad = in.heading_rad;
  }
  out.readings._buffer = readings.data();
  out.readings._length = static_cast<uint32_t>(readings.size());
  out.readings._maximum = static_cast<uint32_t>(readings.size());
  out.readings._release = false;
}

pmesh_RobotState to_idl(const RobotStateData& s) {
  pmesh_RobotState out{};
  out.stamp_ns = s.stamp_ns;
  out.link = to_idl(s.link);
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

WheelRequest from_idl(const pmesh_WheelCommand& c) {
  return WheelRequest{c.left_mps, c.right_mps, c.stamp_ns};
}

}  // namespace pmesh::sip_bridge
