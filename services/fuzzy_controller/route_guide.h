// RouteGuide: the goal-seeking mode's planned route (an extension, off unless asked for; the
// published controller has no goal at all). The benchmark showed the reactive goal seeker's two
// failure modes: it is pulled back into a wall between it and the goal (a doorway a metre aside
// is invisible to its four inputs), and it circles or turns back in cluttered places. Instead of
// the goal's bearing, the rule base gets the bearing to a waypoint lookahead_m along a route to
// the goal, planned (plan_route) through the map the sonars have drawn so far (SonarMap) and
// planned again every replan_s as the map fills in. The rule base and the turn hold still decide
// near obstacles, so the route cannot drive the robot into anything the rules avoid.
//
// When the map shuts every way (sonar arcs can paint a narrow doorway closed), the guide plans
// again with tight_clearance_m; if that fails too, through the map's walls at wall_cost a cell
// (the route then crosses the thinnest, most likely the doorway, and the sonars open it as the
// robot comes near). Only a goal outside the map leaves the robot heading for the goal itself.
//
// With `localize` (--map-localize), the guide also keeps the odometry's drift out of the map:
// the readings of each replan period wait undrawn, are tried against the map (match_to_map), and
// the offset that fits them best corrects the pose from then on (the map-from-odometry transform
// the core applies to every odometry pose) before they are drawn. No DDS; the controller core
// feeds it each step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <vector>

#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/map_matcher.h"
#include "services/fuzzy_controller/route_planner.h"
#include "services/fuzzy_controller/sensor_snapshot.h"
#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct RouteGuideConfig {
  SonarMapConfig map;
  RoutePlannerConfig planner;
  double tight_clearance_m = 0.22;  // the second try's clearance when no route has planner's
  double wall_cost = 20;            // the last try's cost factor of crossing an obstacle cell
  double lookahead_m = 0.8;         // the waypoint: this far along the route from the robot
  double replan_s = 0.5;
  std::optional<MapMatchConfig> localize;  // correct the odometry's drift against the map
};

// Where the map's frame lies from the odometry's: map = R(theta) odometry + (x, y).
struct MapFromOdometry {
  double x_m = 0, y_m = 0, theta_rad = 0;
  OdometrySnapshot apply(const OdometrySnapshot& odometry) const;
};

struct RouteStep {
  double bearing_rad = 0;     // what the rule base gets as goal_bearing this step
  bool on_route = false;      // false: heading for the goal itself (no route in the map)
  bool through_wall = false;  // the route crosses what the map holds for an obstacle
  double route_left_m = 0;    // the route's length from the robot to the goal
  RoutePoint waypoint;        // odometry frame
  std::string event;          // a change at this step ("" none), for the decision's reason
};

class RouteGuide {
 public:
  explicit RouteGuide(RouteGuideConfig config = {});

  // `pose` is the robot's pose in the map's frame (to_map of the fresh odometry pose), `goal` the
  // goal in the same frame.
  RouteStep step(const SonarSnapshot& sonar, const OdometrySnapshot& pose, RoutePoint goal,
                 int64_t now_ns);

  // The route's point nearest `pose` (the map's frame): its index and distance. The route must
  // have been found.
  struct Nearest {
    size_t index = 0;
    double distance_m = 0;
  };
  Nearest nearest_point(const OdometrySnapshot& pose) const;
  // The point `ahead_m` along the route from its point nearest `pose`, or the goal when the route
  // ends sooner or there is none.
  RoutePoint point_along(const OdometrySnapshot& pose, double ahead_m, RoutePoint goal) const;

  const SonarMap& map() const { return map_; }
  SonarMap& map() { return map_; }  // tests draw on it
  const Route& route() const { return route_; }
  // The odometry's drift as corrected so far (identity without `localize`), and how many
  // replans corrected it.
  const MapFromOdometry& map_from_odometry() const { return map_from_odometry_; }
  OdometrySnapshot to_map(const OdometrySnapshot& odometry) const {
    return map_from_odometry_.apply(odometry);
  }
  int corrections() const { return corrections_; }

 private:
  void replan(RoutePoint from, RoutePoint goal, std::string& event);

  RouteGuideConfig config_;
  SonarMap map_;
  Route route_;
  int64_t planned_ns_ = INT64_MIN;
  int last_try_ = 1;  // which try found the last route: 1 normal, 2 tight, 3 through walls, 0 none
  std::vector<MapReading> pending_;  // with `localize`: this period's readings, not drawn yet
  MapFromOdometry map_from_odometry_;
  int corrections_ = 0;
};

}  // namespace pmesh::fuzzy
