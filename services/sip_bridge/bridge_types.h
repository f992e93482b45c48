// The bridge core's own output types: a sonar scan and the robot's state in SI units, as plain
// C++ values. The DDS adapter converts them to SonarScan and RobotState (idl_conversion.h); the
// core, its sink and their tests never see a generated IDL struct.
#pragma once

#include <cstdint>
#include <vector>

#include "services/sip_bridge/session.h"

namespace pmesh::sip_bridge {

// One transducer's latest range (robot frame: x forward, y left).
struct SonarReadingData {
  int index = 0;      // transducer number, ARCOS numbering
  float range_m = 0;  // equals the scan's max_range_m when there was no echo
  bool echo = false;  // false when nothing was in range
  float age_s = 0;    // seconds between the measurement and the scan's stamp
  float x_m = 0;      // transducer position
  float y_m = 0;
  float heading_rad = 0;  // beam axis, counter-clockwise from x
};

// The sonar ring at one SIP.
struct SonarScanData {
  int64_t stamp_ns = 0;  // mesh clock, ns since the epoch
  float min_range_m = 0;
  float max_range_m = 0;
  float beam_width_rad = 0;
  std::vector<SonarReadingData> readings;  // by index
};

// What the robot reports plus the bridge's view of the link and of the commands it forwarded.
struct RobotStateData {
  int64_t stamp_ns = 0;
  LinkStatus link = LinkStatus::Disconnected;
  double x_m = 0;  // odometry, metres, wrap-around resolved
  double y_m = 0;
  double theta_rad = 0;
  float v_left_mps = 0;
  float v_right_mps = 0;
  float v_mps = 0;
  float omega_radps = 0;
  float battery_v = 0;
  bool stalled_left = false;
  bool stalled_right = false;
  bool motors_enabled = false;
  bool sonar_enabled = false;
  bool command_timeout = false;  // the watchdog stopped the robot
  float commanded_left_mps = 0;  // last sent to the robot, after clamping
  float commanded_right_mps = 0;
  uint32_t commands_clamped = 0;
  uint32_t commands_rejected = 0;
  uint32_t bad_packets = 0;
  uint32_t sips_received = 0;
  uint32_t reconnects = 0;
};

}  // namespace pmesh::sip_bridge
