#include "services/fuzzy_controller/route_follower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pmesh::fuzzy {

namespace {
int64_t seconds(double s) {
  return static_cast<int64_t>(s * 1e9);
}
}  // namespace

int RouteFollower::blocking_sonar(const std::vector<EchoPoint>& echoes,
                                  double direction_rad) const {
  // An echo inside the body itself is no obstacle (an echo off the robot's own frame), as in
  // TurnClearance.
  return echo_in_strip(
      echoes, direction_rad,
      {config_.half_length_m, config_.half_width_m, config_.half_width_m + config_.margin_m,
       config_.half_length_m + config_.check_ahead_m});
}

FollowStep RouteFollower::step(double bearing_rad, double front_m, const SonarSnapshot& sonar,
                               int64_t now_ns) {
  return step(bearing_rad, front_m, axis_echo_points(sonar, config_.max_reading_age_s), now_ns);
}

FollowStep RouteFollower::step(double bearing_rad, double front_m,
                               const std::vector<EchoPoint>& echoes, int64_t now_ns) {
  FollowStep s;
  char why[112];
  if (now_ns < yield_until_ns_) {
    std::snprintf(why, sizeof why, "an echo was in the path (%.0f s)", yield_s_);
    s.reason = why;
    return s;
  }
  // Driving on, the body sweeps the strip ahead and the one towards the waypoint; turning on the
  // spot to a waypoint aside, it will drive along the latter next (what the turn itself sweeps
  // is the turn clearance's to check).
  bool on_the_spot = std::abs(bearing_rad) > config_.turn_in_place_rad;
  const int ahead = on_the_spot ? -1 : blocking_sonar(echoes, 0);
  const int towards = blocking_sonar(echoes, bearing_rad);
  // Blocked straight ahead, clear towards the waypoint: the robot meets a narrow doorway at a
  // slant (a frame in the strip ahead, the gap the route goes through beside it). Handing back
  // then let the rule base turn away from the doorway for up to max_yield_s; facing the waypoint
  // on the spot first makes the strip ahead the clear one.
  const bool face_first =
      ahead >= 0 && towards < 0 && std::abs(bearing_rad) >= config_.face_waypoint_min_rad;
  if (face_first) on_the_spot = true;
  const int blocker = face_first ? -1 : ahead >= 0 ? ahead : towards;
  if (blocker >= 0) {
    // A short spell since the last yield: the two are taking turns at the same place, so the
    // rule base gets longer (the way round is its to find).
    const bool short_spell = driving_since_ns_ == INT64_MIN ||
                             now_ns - driving_since_ns_ < seconds(config_.settled_spell_s);
    yield_s_ =
        short_spell && yield_s_ > 0 ? std::min(2 * yield_s_, config_.max_yield_s) : config_.yield_s;
    yield_until_ns_ = now_ns + seconds(yield_s_);
    driving_since_ns_ = INT64_MIN;
    std::snprintf(why, sizeof why, "sonar %d echoes in the path %s", blocker,
                  on_the_spot ? "towards the waypoint" : "ahead");
    s.reason = why;
    return s;
  }
  if (driving_since_ns_ == INT64_MIN) driving_since_ns_ = now_ns;
  s.driving = true;
  if (on_the_spot) {
    // No forward motion: what the body sweeps is the turn clearance's to check.
    const int way = bearing_rad > 0 ? +1 : -1;
    s.left_mps = -way * config_.turn_mps;
    s.right_mps = way * config_.turn_mps;
    if (face_first)
      std::snprintf(why, sizeof why,
                    "sonar %d echoes in the path ahead, not towards the waypoint: facing it "
                    "(%+.2f rad off)",
                    ahead, bearing_rad);
    else
      std::snprintf(why, sizeof why, "turning to the waypoint (%+.2f rad off)", bearing_rad);
  } else {
    const double turn = std::clamp(config_.heading_gain_mps * bearing_rad, -config_.max_turn_mps,
                                   config_.max_turn_mps);
    // Slower the more the waypoint lies aside (a tighter bend where the route turns) and the
    // nearer the front (a doorway is passed slowly).
    const double forward =
        std::clamp(std::min(config_.cruise_mps * std::cos(bearing_rad),
                            config_.slow_gain * (front_m - config_.stop_front_m)),
                   0.0, config_.cruise_mps);
    s.left_mps = forward - turn;
    s.right_mps = forward + turn;
    std::snprintf(why, sizeof why, "driving to the waypoint (%+.2f rad off) at %.2f m/s",
                  bearing_rad, forward);
  }
  s.reason = why;
  return s;
}

}  // namespace pmesh::fuzzy
