// Topic samples with known values for the dashboard's unit tests, built as the dashboard's own
// sample types (what the DDS adapter hands the model).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "dashboard/mesh_samples.h"

namespace pmesh::dashboard::testing {

inline constexpr int64_t kSecond = 1'000'000'000;

// A front-ring scan with the given eight ranges (all echoes), standard P3-AT headings.
struct SonarSample {
  SonarScanSample scan;

  SonarSample(const std::string& robot, const std::array<float, 8>& ranges, uint64_t seq,
              int64_t stamp_ns) {
    static constexpr std::array<float, 8> kHeadingDeg{90, 50, 30, 10, -10, -30, -50, -90};
    for (int i = 0; i < 8; ++i) {
      SonarReadingSample r;
      r.index = i;
      r.range_m = ranges[static_cast<std::size_t>(i)];
      r.echo = true;
      r.heading_rad = kHeadingDeg[static_cast<std::size_t>(i)] * 3.14159265f / 180.0f;
      scan.readings.push_back(r);
    }
    scan.robot = robot;
    scan.seq = seq;
    scan.stamp_ns = stamp_ns;
    scan.min_range_m = 0.1f;
    scan.max_range_m = 5.0f;
  }
  // The whole ring: the front eight, then the rear ring's 8-15.
  SonarSample(const std::string& robot, const std::array<float, 8>& front,
              const std::array<float, 8>& rear, uint64_t seq, int64_t stamp_ns)
      : SonarSample(robot, front, seq, stamp_ns) {
    static constexpr std::array<float, 8> kRearHeadingDeg{-90, -130, -150, -170, 170, 150, 130, 90};
    for (int i = 0; i < 8; ++i) {
      SonarReadingSample r;
      r.index = 8 + i;
      r.range_m = rear[static_cast<std::size_t>(i)];
      r.echo = r.range_m < 5.0f;
      r.heading_rad = kRearHeadingDeg[static_cast<std::size_t>(i)] * 3.14159265f / 180.0f;
      scan.readings.push_back(r);
    }
  }
};

inline RobotStateSample robot_state(const std::string& robot, float v_left, float v_right,
                                    uint64_t seq, int64_t stamp_ns) {
  RobotStateSample s{};
  s.robot = robot;
  s.seq = seq;
  s.stamp_ns = stamp_ns;
  s.link = LinkStatus::Connected;
  s.x_m = 1.25;
  s.y_m = -0.5;
  s.v_left_mps = v_left;
  s.v_right_mps = v_right;
  s.battery_v = 12.9f;
  s.sips_received = 321;
  return s;
}

inline WheelCommandSample wheel_command(const std::string& robot, float left, float right,
                                        uint64_t seq, int64_t stamp_ns) {
  WheelCommandSample c{};
  c.robot = robot;
  c.seq = seq;
  c.stamp_ns = stamp_ns;
  c.left_mps = left;
  c.right_mps = right;
  c.source = "fuzzy-controller";
  return c;
}

inline ControllerTraceSample controller_trace(const std::string& robot, ControllerMode mode,
                                              uint64_t seq, int64_t stamp_ns) {
  ControllerTraceSample t{};
  t.robot = robot;
  t.seq = seq;
  t.stamp_ns = stamp_ns;
  t.left_front_m = 0.84f;
  t.right_front_m = 1.62f;
  t.front_m = 2.37f;
  t.left_front_source = InputSource::Sonar;
  t.right_front_source = InputSource::Sonar;
  t.front_source = InputSource::Stereo;
  t.mode = mode;
  t.reason = "front from the forward sonars";
  return t;
}

inline StereoObstacleSample stereo_obstacle(const std::string& robot, float front, uint64_t seq,
                                            int64_t stamp_ns) {
  StereoObstacleSample o{};
  o.robot = robot;
  o.seq = seq;
  o.stamp_ns = stamp_ns;
  o.obstacle = true;
  o.front_distance_m = front;
  o.contour_points = 300;
  o.matched_points = 120;
  return o;
}

inline ServiceStatusSample service_status(const std::string& robot, const std::string& service,
                                          ServiceState state, uint64_t seq, int64_t stamp_ns) {
  ServiceStatusSample s{};
  s.robot = robot;
  s.service = service;
  s.seq = seq;
  s.stamp_ns = stamp_ns;
  s.state = state;
  return s;
}

}  // namespace pmesh::dashboard::testing
