// RobotParameters: the robot-specific numbers the bridge needs to turn SIP units into SI units
// and wheel speeds into VEL2 bytes, with the Pioneer 3-AT's values (ARIA's params/p3at.p and the
// robot's specifications, see services/arcos/README.md) as defaults.
#pragma once

#include <array>
#include <cstddef>

#include "services/arcos/p3at.h"

namespace pmesh::sip_bridge {

struct SonarPose {
  double x_m = 0;          // transducer position in the robot frame, x forward
  double y_m = 0;          // y left
  double heading_rad = 0;  // beam axis, counter-clockwise from x
};

struct RobotParameters {
  double dist_conv_factor = arcos::p3at::kDistConvFactor;  // SIP x/y units to mm
  // SIP heading units to rad: 2 pi / 4096 exactly (ARIA writes it rounded, 0.001534; the exact
  // value keeps a full turn a full turn and a half turn at pi).
  double angle_conv_factor = 2 * 3.14159265358979323846 / 4096;
  double vel_conv_factor = 1.0;    // SIP wheel velocity units to mm/s
  double range_conv_factor = 1.0;  // SIP sonar range units to mm
  // Rotational speed from wheel speeds, rad/s per mm/s of (right - left) / 2; used only when the
  // SIP lacks the optional rotational velocity field.
  double diff_conv_factor = 0.0034;
  double vel2_divisor_mm_s = arcos::p3at::kVel2DivisorMmS;  // one VEL2 unit in mm/s
  double max_wheel_speed_mps = 0.7;  // the P3-AT's top speed; faster commands are clamped
  // Sonar: readings at or beyond max_range are "no echo" (the firmware reports about 5000 mm,
  // or more, when nothing echoed).
  double sonar_min_range_m = 0.15;
  double sonar_max_range_m = 5.0;
  double sonar_beam_width_rad = 0.5236;  // about 30 degrees
  // The whole ring by number: the front ring 0-7, the rear ring 8-15.
  std::array<SonarPose, arcos::p3at::kSonarCount> sonars = default_p3at_sonars();

  static constexpr std::array<SonarPose, arcos::p3at::kSonarCount> default_p3at_sonars() {
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    std::array<SonarPose, arcos::p3at::kSonarCount> poses{};
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const arcos::p3at::SonarMount m = arcos::p3at::sonar_mount(i);
      poses[i] = {m.x_mm / 1000.0, m.y_mm / 1000.0, m.heading_deg * kDeg};
    }
    return poses;
  }
};

}  // namespace pmesh::sip_bridge
