// Widest route: how wide the roomiest way from a world's start to its goal is, static obstacles
// only. The generator only promises a route wider than the robot (WorldValidity); how much wider
// decides whether a sonar-guided robot gets through, so the avoidance benchmark reports goals
// reached against it. The width is twice the largest clearance at which FreeSpaceGrid (every
// obstacle inflated by that clearance) still joins start and goal: a bottleneck measure, found by
// bisection to within a grid cell.
#pragma once

#include <optional>

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct RouteWidth {
  double width_m = 0;   // the widest route's narrowest place, metres
  double length_m = 0;  // that route's length (shortest at that clearance)
};

// nullopt when the world has no goal or no route joins start and goal at all.
std::optional<RouteWidth> widest_route(const WorldSpec& spec, double cell_m = 0.05,
                                       double max_width_m = 4.0);

}  // namespace pmesh::sim
