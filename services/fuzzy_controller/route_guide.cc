#include "services/fuzzy_controller/route_guide.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pmesh::fuzzy {

OdometrySnapshot MapFromOdometry::apply(const OdometrySnapshot& odometry) const {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  OdometrySnapshot p = odometry;
  p.x_m = c * odometry.x_m - s * odometry.y_m + x_m;
  p.y_m = s * odometry.x_m + c * odometry.y_m + y_m;
  p.theta_rad = std::remainder(odometry.theta_rad + theta_rad, 2 * M_PI);
  return p;
}

RouteGuide::RouteGuide(RouteGuideConfig config) : config_(config), map_(config.map) {}

void RouteGuide::replan(RoutePoint from, RoutePoint goal, std::string& event) {
  RoutePlannerConfig c = config_.planner;
  int found_by = 0;
  route_ = plan_route(map_, from, goal, c);
  if (route_.found) found_by = 1;
  if (!route_.found) {
    c.clearance_m = std::min(c.clearance_m, config_.tight_clearance_m);
    route_ = plan_route(map_, from, goal, c);
    if (route_.found) found_by = 2;
  }
  if (!route_.found) {
    c.wall_cost = config_.wall_cost;
    route_ = plan_route(map_, from, goal, c);
    if (route_.found) found_by = 3;
  }
  static const char* const kEvents[] = {
      "no route: the goal is outside the sonar map, heading for it",
      "a free route to the goal again",
      "only a tight route to the goal (clearance below the planner's)",
      "no free route in the sonar map: planning through its thinnest wall",
  };
  // Say each change of the kind of route, not each replan.
  if (found_by != last_try_ && !(found_by == 1 && last_try_ == 2)) event = kEvents[found_by];
  last_try_ = found_by;
}

RouteGuide::Nearest RouteGuide::nearest_point(const OdometrySnapshot& pose) const {
  Nearest n{0, std::numeric_limits<double>::infinity()};
  for (size_t k = 0; k < route_.points.size(); ++k) {
    const double d = std::hypot(route_.points[k].x_m - pose.x_m, route_.points[k].y_m - pose.y_m);
    if (d < n.distance_m) n = {k, d};
  }
  return n;
}

RoutePoint RouteGuide::point_along(const OdometrySnapshot& pose, double ahead_m,
                                   RoutePoint goal) const {
  if (!route_.found || route_.points.empty()) return goal;
  // From the route's point nearest the robot, walk ahead_m along it.
  const auto& pts = route_.points;
  double walked = 0;
  size_t k = nearest_point(pose).index;
  while (k + 1 < pts.size() && walked < ahead_m) {
    walked += std::hypot(pts[k + 1].x_m - pts[k].x_m, pts[k + 1].y_m - pts[k].y_m);
    ++k;
  }
  return k + 1 < pts.size() ? pts[k] : goal;
}

RouteStep RouteGuide::step(const SonarSnapshot& sonar, const OdometrySnapshot& pose_in_map,
                           RoutePoint goal, int64_t now_ns) {
  OdometrySnapshot pose = pose_in_map;
  if (config_.localize) {
    const std::vector<MapReading> fresh = map_.new_readings(sonar, pose);
    pending_.insert(pending_.end(), fresh.begin(), fresh.end());
  } else {
    map_.integrate(sonar, pose);
  }
  RouteStep s;
  if (planned_ns_ == INT64_MIN ||
      static_cast<double>(now_ns - planned_ns_) * 1e-9 >= config_.replan_s) {
    if (config_.localize) {
      const MatchResult m = match_to_map(map_, pending_, pose, *config_.localize);
      if (m.matched) {
        // The offset turns about the robot, then shifts: so does the transform, and the pose.
        MapFromOdometry& t = map_from_odometry_;
        const double c = std::cos(m.dtheta_rad), sn = std::sin(m.dtheta_rad);
        const double rx = t.x_m - pose.x_m, ry = t.y_m - pose.y_m;
        t.x_m = pose.x_m + c * rx - sn * ry + m.dx_m;
        t.y_m = pose.y_m + sn * rx + c * ry + m.dy_m;
        t.theta_rad = std::remainder(t.theta_rad + m.dtheta_rad, 2 * M_PI);
        for (MapReading& r : pending_)
          r = corrected(r, m.dx_m, m.dy_m, m.dtheta_rad, pose.x_m, pose.y_m);
        pose.x_m += m.dx_m;  // the robot is the turn's centre: only the shift moves it
        pose.y_m += m.dy_m;
        pose.theta_rad = std::remainder(pose.theta_rad + m.dtheta_rad, 2 * M_PI);
        ++corrections_;
      }
      for (const MapReading& r : pending_)
        map_.draw(r);
      pending_.clear();
    }
    replan({pose.x_m, pose.y_m}, goal, s.event);
    planned_ns_ = now_ns;
  }
  s.waypoint = goal;
  if (route_.found && !route_.points.empty()) {
    const auto& pts = route_.points;
    const Nearest nearest = nearest_point(pose);
    s.waypoint = point_along(pose, config_.lookahead_m, goal);
    s.on_route = true;
    s.through_wall = last_try_ == 3;
    double left = nearest.distance_m;
    for (size_t j = nearest.index; j + 1 < pts.size(); ++j)
      left += std::hypot(pts[j + 1].x_m - pts[j].x_m, pts[j + 1].y_m - pts[j].y_m);
    s.route_left_m = left;
  } else {
    s.route_left_m = std::hypot(goal.x_m - pose.x_m, goal.y_m - pose.y_m);
  }
  s.bearing_rad = std::remainder(
      std::atan2(s.waypoint.y_m - pose.y_m, s.waypoint.x_m - pose.x_m) - pose.theta_rad, 2 * M_PI);
  return s;
}

}  // namespace pmesh::fuzzy
