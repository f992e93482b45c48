// RouteFollower: goal mode's optional driver along the planned route (an extension, off unless
// asked for; the published controller has no goal and no route). The benchmark found that a
// route through the sonar map does find the doorway in a wall, but handing the rule base only the
// waypoint's bearing is not enough: at the doorway, the door frames are "near" on both sides
// (its `near` ends at 0.5 m, and a 0.8 m doorway leaves 0.15 m beside the body), so the rules
// turn the robot away from the very gap the route goes through.
//
// So while the way ahead is clear, the follower owns the wheels: it steers for the route's
// waypoint (turning on the spot when it lies more than turn_in_place_rad off the heading) at up
// to cruise_mps, slower as the front distance falls towards stop_front_m. The way is clear when
// no fresh echo, put on its beam's axis, lies in the body's path: the strip half_width_m +
// margin_m each side, from the body's centre to check_ahead_m beyond its front, both straight
// ahead and turned towards the waypoint (the arc the robot drives lies between the two). The
// core puts an echo the sonar map explains on the map's obstacle cell instead (EchoPoint: a door
// frame at a cone's edge is beside the path, not in it). Anything in that path (a person stepping
// in, a wall the map had wrong) hands the wheels back to the rule base for yield_s, so the two do
// not take turns at every scan; if they take turns all the same (the follower drives less than
// settled_spell_s between yields), each yield is twice the last, up to max_yield_s. A waypoint
// far aside is turned to on the spot only when the strip towards it is clear; so is one at least
// face_waypoint_min_rad aside when only the strip ahead is blocked (a narrow doorway met at a
// slant). The emergency stop
// and the turn clearance act on the follower's output as on the rules'. No DDS; the controller
// core asks it each step.
#pragma once

#include <cstdint>
#include <string>

#include <vector>

#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct RouteFollowConfig {
  double cruise_mps = 0.35;        // forward speed with the waypoint straight ahead, way open: the
                                   // published rule base's cruise
  double slow_gain = 0.6;          // forward speed at most this times (front - stop_front_m)
  double stop_front_m = 0.25;      // the emergency stop's distance (the core sets it)
  double heading_gain_mps = 0.3;   // turn speed (per wheel) per radian off the waypoint
  double max_turn_mps = 0.15;      // the most turn while driving on
  double turn_in_place_rad = 0.8;  // the waypoint farther off the heading: turn on the spot
  double turn_mps = 0.2;           // wheel speed of that turn on the spot
  double face_waypoint_min_rad = 0.1;  // blocked ahead, clear towards a waypoint this far off:
                                       // face it on the spot instead of handing back
  double half_length_m = 0.26;         // the body about its centre (508 x 497 mm)
  double half_width_m = 0.25;
  double margin_m = 0.0;           // the path strip is this much wider than the body
  double check_ahead_m = 0.5;      // and reaches this far beyond its front
  double yield_s = 2.0;            // after an echo in the path, the rule base drives this long,
  double max_yield_s = 16.0;       // doubled up to this while the follower's spells between yields
  double settled_spell_s = 4.0;    // last shorter than this (the two take turns at one place)
  double max_reading_age_s = 1.0;  // the fusion's (the core sets it)
};

struct FollowStep {
  bool driving = false;  // false: the rule base decides this step
  double left_mps = 0;
  double right_mps = 0;
  std::string reason;  // why (a blocking echo, or how the waypoint lies)
};

class RouteFollower {
 public:
  explicit RouteFollower(RouteFollowConfig config = {}) : config_(config) {}

  // One step towards a waypoint `bearing_rad` off the heading (left positive), with the
  // measured front distance `front_m` and the scan's echoes placed on their axes.
  FollowStep step(double bearing_rad, double front_m, const SonarSnapshot& sonar, int64_t now_ns);
  // The same with the echoes placed by the caller (map_echo_points).
  FollowStep step(double bearing_rad, double front_m, const std::vector<EchoPoint>& echoes,
                  int64_t now_ns);

  // The first echo (its sonar number) that lies in the path strip turned `direction_rad` from
  // the heading; -1 none.
  int blocking_sonar(const std::vector<EchoPoint>& echoes, double direction_rad = 0) const;
  int blocking_sonar(const SonarSnapshot& sonar, double direction_rad = 0) const {
    return blocking_sonar(axis_echo_points(sonar, config_.max_reading_age_s), direction_rad);
  }

  const RouteFollowConfig& config() const { return config_; }

 private:
  RouteFollowConfig config_;
  int64_t yield_until_ns_ = INT64_MIN;
  int64_t driving_since_ns_ = INT64_MIN;  // the current spell's start; INT64_MIN not driving
  double yield_s_ = 0;                    // the last yield's length
};

}  // namespace pmesh::fuzzy
