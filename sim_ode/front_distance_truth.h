// The true front distance: how far ahead of the robot's centre (along its x axis) the nearest
// obstacle footprint reaches into the region stereo-depth reports on, a rectangle ahead of the
// robot (from min_forward to max_range, within half_width of its centre line). It is the truth
// the stereo front distance is judged against.
#pragma once

#include <optional>

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct FrontRegionSpec {
  double min_forward = 0.05;
  double max_range = 3.5;
  double half_width = 0.4;
};

// Nothing in the region: nullopt.
std::optional<double> true_front_distance(const WorldSpec& world, const Pose2D& robot,
                                          const FrontRegionSpec& region);

}  // namespace pmesh::sim
