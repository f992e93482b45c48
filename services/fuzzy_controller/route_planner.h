// plan_route: the shortest comfortable way through a SonarMap, by A* on its cells (8-connected).
// Cells nearer an obstacle cell than clearance_m are impassable (the robot is 0.50 m wide), and
// cells nearer than comfort_m cost more, so routes keep to the middle of corridors and doorways
// instead of grazing their edges. Unknown cells are free: a route is a guess through what has not
// been seen, corrected as the sonars see it.
//
// The robot often stands nearer a wall than clearance_m (it turned beside one); cells within
// escape_m of its start may then be crossed anyway, so it can plan its way out. Likewise the goal
// counts as reached at any passable cell within goal_slack_m of it (a goal beside a wall). The
// search is bounded to the box of start and goal grown by margin_m. No DDS.
#pragma once

#include <vector>

#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct RoutePlannerConfig {
  double clearance_m = 0.3;  // nearer an obstacle than this: impassable
  double comfort_m = 0.7;    // nearer than this costs extra
  double comfort_cost =
      4.0;  // extra cost factor per step at zero clearance, falling to 0 at comfort_m
  double escape_m = 0.5;
  double goal_slack_m = 0.3;
  double margin_m = 4.0;
  // 0: obstacle cells and cells within clearance_m are impassable. Above 0 they may be crossed at
  // this many times a free step's cost: the last resort when sonar arcs have painted a doorway
  // shut, which then leads through the map's thinnest wall (where the doorway most likely is).
  double wall_cost = 0;
};

struct RoutePoint {
  double x_m = 0, y_m = 0;
};

struct Route {
  bool found = false;
  std::vector<RoutePoint> points;  // cell centres from the start's to the goal's, odometry frame
  double length_m = 0;
  int expanded = 0;  // cells the search expanded (the benchmark's measure of its work)
};

Route plan_route(const SonarMap& map, RoutePoint from, RoutePoint to,
                 const RoutePlannerConfig& config = {});

}  // namespace pmesh::fuzzy
