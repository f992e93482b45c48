// Topic samples with known values for the dashboard's unit tests, built as the C structs a DDS
// reader would hand over (sequences point at storage the builder owns).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ControllerTrace.h"
#include "RobotState.h"
#include "ServiceStatus.h"
#include "SonarScan.h"
#include "StereoObstacle.h"
#include "WheelCommand.h"
#include "idl/runtime/idl_fields.h"

namespace pmesh::dashboard::testing {

inline constexpr int64_t kSecond = 1'000'000'000;

// A front-ring scan with the given eight ranges (all echoes), standard P3-AT headings.
struct SonarSample {
  std::vector<pmesh_SonarReading> readings;
  pmesh_SonarScan scan{};

  SonarSample(const std::string& robot, const std::array<float, 8>& ranges, uint64_t seq,
              int64_t stamp_ns) {
    static constexpr std::array<float, 8> kHeadingDeg{90, 50, 30, 10, -10, -30, -50, -90};
    for (int i = 0; i < 8; ++i) {
      pmesh_SonarReading r{};
      r.index = static_cast<uint8_t>(i);
      r.range_m = ranges[static_cast<std::size_t>(i)];
      r.echo = true;
      r.heading_rad = kHeadingDeg[static_cast<std::size_t>(i)] * 3.14159265f / 180.0f;
      readings.push_back(r);
    }
    set_text(scan.robot, robot);
    scan.seq = seq;
    scan.stamp_ns = stamp_ns;
    scan.min_range_m = 0.1f;
    scan.max_range_m = 5.0f;
    borrow_into(scan.readings, std::span(readings));
  }
  // The whole ring: the front eight, then the rear ring's 8-15.
  SonarSample(const std::string& robot, const std::array<float, 8>& front,
              const std::array<float, 8>& rear, uint64_t seq, int64_t stamp_ns)
      : SonarSample(robot, front, seq, stamp_ns) {
    static constexpr std::array<float, 8> kRearHeadingDeg{-90, -130, -150, -170, 170, 150, 130, 90};
    for (int i = 0; i < 8; ++i) {
      pmesh_SonarReading r{};
      r.index = static_cast<uint8_t>(8 + i);
      r.range_m = rear[static_cast<std::size_t>(i)];
      r.echo = r.range_m < 5.0f;
      r.heading_rad = kRearHeadingDeg[static_cast<std::size_t>(i)] * 3.14159265f / 180.0f;
      readings.push_back(r);
    }
    borrow_into(scan.readings, std::span(readings));
  }
};

inline pmesh_RobotState robot_state(const std::string& robot, float v_left, float v_right,
                                    uint64_t seq, int64_t stamp_ns) {
  pmesh_RobotState s{};
  set_text(s.robot, robot);
  s.seq = seq;
  s.stamp_ns = stamp_ns;
  s.link = pmesh_LINK_CONNECTED;
  s.x_m = 1.25;
  s.y_m = -0.5;
  s.v_left_mps = v_left;
  s.v_right_mps = v_right;
  s.battery_v = 12.9f;
  s.sips_received = 321;
  return s;
}

inline pmesh_WheelCommand wheel_command(const std::string& robot, float left, float right,
                                        uint64_t seq, int64_t stamp_ns) {
  pmesh_WheelCommand c{};
  set_text(c.robot, robot);
  c.seq = seq;
  c.stamp_ns = stamp_ns;
  c.left_mps = left;
  c.right_mps = right;
  set_text(c.source, "fuzzy-controller");
  return c;
}

inline pmesh_ControllerTrace controller_trace(const std::string& robot, pmesh_ControllerMode mode,
                                              uint64_t seq, int64_t stamp_ns) {
  pmesh_ControllerTrace t{};
  set_text(t.robot, robot);
  t.seq = seq;
  t.stamp_ns = stamp_ns;
  t.left_front_m = 0.84f;
  t.right_front_m = 1.62f;
  t.front_m = 2.37f;
  t.left_front_source = pmesh_SOURCE_SONAR;
  t.right_front_source = pmesh_SOURCE_SONAR;
  t.front_source = pmesh_SOURCE_STEREO;
  t.mode = mode;
  set_text(t.reason, "front from the forward sonars");
  return t;
}

inline pmesh_StereoObstacle stereo_obstacle(const std::string& robot, float front, uint64_t seq,
                                            int64_t stamp_ns) {
  pmesh_StereoObstacle o{};
  set_text(o.robot, robot);
  o.seq = seq;
  o.stamp_ns = stamp_ns;
  o.obstacle = true;
  o.front_distance_m = front;
  o.contour_points = 300;
  o.matched_points = 120;
  return o;
}

inline pmesh_ServiceStatus service_status(const std::string& robot, const std::string& service,
                                          pmesh_ServiceState state, uint64_t seq,
                                          int64_t stamp_ns) {
  pmesh_ServiceStatus s{};
  set_text(s.robot, robot);
  set_text(s.service, service);
  s.seq = seq;
  s.stamp_ns = stamp_ns;
  s.state = state;
  return s;
}

}  // namespace pmesh::dashboard::testing
