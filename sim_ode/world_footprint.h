// The plan view of a world's static obstacles: each box as an oriented rectangle, and the
// axis-aligned bounds of them all with the cylinders. The free-space grid and the trajectory
// picture both start from it, then grow the bounds by what they must also cover (the start, the
// goal, a path).
#pragma once

#include <limits>
#include <vector>

#include "sim_ode/geometry2d.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct Bounds2D {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  void grow(double x, double y);
  void grow(const OrientedRect& rect);  // by its four corners
};

struct WorldFootprint {
  std::vector<OrientedRect> boxes;  // one per WorldSpec::boxes entry, in the same order
  Bounds2D bounds;                  // of the boxes and the cylinders
};

WorldFootprint world_footprint(const WorldSpec& spec);

}  // namespace pmesh::sim
