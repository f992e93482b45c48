// write_map_image: what goal mode believes, as a picture (`--map-dump`): the SonarMap's cells
// (obstacle black, free white, unknown grey, shaded by their log-odds), the planned route (red),
// the robot (blue) and the goal (green), one pixel per cell, cropped to the part of the grid the
// sonars have drawn plus a margin. The route's failures (a doorway painted shut, a route through a
// wall that is not there) are seen in the map, not in the trajectory, so this is how to look at
// them. Binary PPM (P6): no image library needed, and every image tool reads it. No DDS.
#pragma once

#include <optional>
#include <string>

#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/route_planner.h"
#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct MapImageContent {
  const SonarMap* map = nullptr;
  const Route* route = nullptr;  // may be null or not found
  std::optional<OdometrySnapshot> pose;
  std::optional<RoutePoint> goal;
  double margin_m = 1.0;  // kept round the drawn cells, the route, the robot and the goal
};

// Writes the picture to `path` (the file is replaced whole: written beside it, then renamed).
// Returns "" or what went wrong.
std::string write_map_image(const MapImageContent& content, const std::string& path);

}  // namespace pmesh::fuzzy
