// The Pioneer 3-AT's protocol-facing facts (services/arcos/README.md), defined once for both ends
// of the link: the bridge converts with them, the simulator's robot and ARCOS server are built
// from them.
#pragma once

#include <array>
#include <cstdint>

namespace pmesh::arcos::p3at {

inline constexpr double kDistConvFactor = 0.465;  // SIP x/y units to mm
inline constexpr double kVel2DivisorMmS = 20.0;   // one VEL2 unit in mm/s

// A sonar transducer as services/arcos/README.md lists it: robot frame, x forward, y left.
struct SonarMount {
  double x_mm;
  double y_mm;
  double heading_deg;  // beam axis, counter-clockwise from x
};

inline constexpr std::size_t kSonarsPerRing = 8;
inline constexpr std::size_t kSonarCount = 16;  // front ring 0-7, rear ring 8-15

inline constexpr std::array<SonarMount, 8> kFrontSonars = {{{147, 136, 90},
                                                            {193, 119, 50},
                                                            {227, 79, 30},
                                                            {245, 27, 10},
                                                            {245, -27, -10},
                                                            {227, -79, -30},
                                                            {193, -119, -50},
                                                            {147, -136, -90}}};

// Sonars 8-15, numbered on from the front ring's last: right side, round the back, left side.
inline constexpr std::array<SonarMount, 8> kRearSonars = {{{-144, -136, -90},
                                                           {-189, -119, -130},
                                                           {-223, -79, -150},
                                                           {-241, -27, -170},
                                                           {-241, 27, 170},
                                                           {-223, 79, 150},
                                                           {-189, 119, 130},
                                                           {-144, 136, 90}}};

// The whole ring by sonar number.
constexpr SonarMount sonar_mount(std::size_t index) {
  return index < kSonarsPerRing ? kFrontSonars[index] : kRearSonars[index - kSonarsPerRing];
}

// Each ring fires one transducer per sonar cycle, both rings at once, in number order (the
// firmware's default polling sequence), so a ring refreshes every 8 cycles.
inline constexpr uint8_t kSonarCycleMs = 40;

// The optional bump rings, front and rear, five segments each.
inline constexpr uint8_t kBumperSegments = 5;

// Configuration-packet figures of the simulated robot (robot units).
inline constexpr uint16_t kRotAccelTopDegS2 = 300;
inline constexpr uint16_t kTransAccelTopMmS2 = 1000;
inline constexpr uint16_t kPwmMax = 1000;
inline constexpr uint16_t kLowBatteryDv = 110;
inline constexpr uint16_t kShutdownVoltageDv = 105;

}  // namespace pmesh::arcos::p3at
