// The Pioneer 3-AT's protocol-facing facts (ARIA's params/p3at.p and services/arcos/README.md),
// defined once for both ends of the link: the bridge converts with them, the simulator's robot and
// ARCOS server are built from them.
#pragma once

#include <array>

namespace pmesh::arcos::p3at {

inline constexpr double kDistConvFactor = 0.465;  // SIP x/y units to mm
inline constexpr double kVel2DivisorMmS = 20.0;   // one VEL2 unit in mm/s

// A front-ring transducer as services/arcos/README.md lists it: robot frame, x forward, y left.
struct SonarMount {
  double x_mm;
  double y_mm;
  double heading_deg;  // beam axis, counter-clockwise from x
};

inline constexpr std::array<SonarMount, 8> kFrontSonars = {{{147, 136, 90},
                                                            {193, 119, 50},
                                                            {227, 79, 30},
                                                            {245, 27, 10},
                                                            {245, -27, -10},
                                                            {227, -79, -30},
                                                            {193, -119, -50},
                                                            {147, -136, -90}}};

}  // namespace pmesh::arcos::p3at
