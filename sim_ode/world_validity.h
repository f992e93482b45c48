// WorldValidity: whether a world is fit for an avoidance run: the start pose leaves the robot's
// footprint clear (start_pose_check.h), no moving obstacle stands on it at the start, the goal
// (when the world has one) is free, and a route from start to goal exists that is wider than the
// robot (FreeSpaceGrid with the obstacles inflated by the robot's half-width).
#pragma once

#include <string>

#include "sim_ode/free_space_grid.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct Validity {
  bool ok = false;
  std::string problem;         // why not, when !ok
  double route_length_m = -1;  // start to goal through free cells; -1 without a goal
};

class WorldValidity {
 public:
  explicit WorldValidity(GridOptions options = {}) : options_(options) {}
  Validity check(const WorldSpec& spec) const;

 private:
  GridOptions options_;
};

}  // namespace pmesh::sim
