#include "services/fuzzy_controller/boundary_follower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pmesh::fuzzy {

namespace {

double seconds(int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

}  // namespace

double BoundaryFollower::range_towards(const SonarSnapshot& sonar, double direction_rad,
                                       double half_cone_rad, double max_reading_age_s) {
  double d = sonar.max_range_m;
  bool measured = false;
  for (const SonarRange& r : sonar.readings) {
    if (!fresh_reading(r, max_reading_age_s)) continue;
    if (std::abs(std::remainder(r.heading_rad - direction_rad, 2 * M_PI)) > half_cone_rad) continue;
    measured = true;
    if (r.echo) d = std::min(d, r.range_m);
  }
  return measured ? d : 0.0;  // no fresh sonar that way: nothing is known to be free
}

double BoundaryFollower::side_distance(const SonarSnapshot& sonar, int side,
                                       double max_reading_age_s) {
  // A sonar at heading phi reads d / |sin(phi)| off a wall alongside at d, so range * |sin(phi)|
  // is that wall's distance whichever sonar sees it. The sonars from 30 to 150 degrees off the
  // heading on that side count: a wall ahead then reads near too (the 30 degree sonar projects it
  // to about 0.6 of its distance), so a follow that starts facing the wall first turns away.
  double d = sonar.max_range_m;
  for (const SonarRange& r : sonar.readings) {
    if (!fresh_echo(r, sonar, max_reading_age_s)) continue;
    const double s = std::sin(r.heading_rad) * side;
    if (s < 0.49) continue;  // sin(30 degrees), with rounding room
    d = std::min(d, r.range_m * s);
  }
  return d;
}

void BoundaryFollower::start_follow(int side, double goal_distance_m, int64_t now_ns) {
  wall_side_ = side;
  hit_distance_m_ = goal_distance_m;
  follow_since_ns_ = now_ns;
  ++follows_;
}

double BoundaryFollower::virtual_bearing(const SonarSnapshot& sonar,
                                         double max_reading_age_s) const {
  const double wall = side_distance(sonar, wall_side_, max_reading_age_s);
  const double turn = std::clamp(config_.wall_gain_rad_per_m * (wall - config_.wall_distance_m),
                                 -config_.away_from_wall_rad, config_.towards_wall_rad);
  return wall_side_ * turn;  // wall on the left (+1): farther than wanted turns left
}

BoundaryStep BoundaryFollower::step(double goal_bearing_rad, double goal_distance_m, double front_m,
                                    const SonarSnapshot& sonar, double max_reading_age_s,
                                    int64_t now_ns) {
  BoundaryStep out;
  out.bearing_rad = goal_bearing_rad;
  char event[160];

  if (wall_side_ != 0) {
    const double followed = seconds(now_ns - follow_since_ns_);
    // Beyond trusted_free_m a missing echo may be a wall met at a grazing angle, not free space.
    const double free_m =
        std::min(config_.trusted_free_m,
                 range_towards(sonar, goal_bearing_rad, config_.goal_cone_rad, max_reading_age_s));
    const double usable = std::clamp(free_m - config_.blocked_front_m, 0.0, goal_distance_m);
    const bool better = goal_distance_m - usable < hit_distance_m_ - config_.leave_margin_m;
    if (followed >= config_.min_follow_s && (better || followed >= config_.max_follow_s)) {
      std::snprintf(event, sizeof event,
                    better ? "boundary left after %.0f s: the goal is %.1f m away, %.1f m free "
                             "towards it (hit point %.1f m)"
                           : "boundary given up after %.0f s (goal %.1f m, %.1f m free, hit "
                             "point %.1f m)",
                    followed, goal_distance_m, free_m, hit_distance_m_);
      out.event = event;
      if (!better) last_stall_side_ = wall_side_;  // the next stall tries the other side
      wall_side_ = 0;
      best_distance_m_ = goal_distance_m;
      progress_since_ns_ = now_ns;
      return out;
    }
    out.wall_side = wall_side_;
    out.bearing_rad = virtual_bearing(sonar, max_reading_age_s);
    return out;
  }

  if (progress_since_ns_ < 0 || goal_distance_m < best_distance_m_ - config_.progress_m) {
    best_distance_m_ = goal_distance_m;
    progress_since_ns_ = now_ns;
  }
  const bool hit = config_.on_hit && front_m < config_.blocked_front_m &&
                   std::abs(goal_bearing_rad) <= config_.goal_ahead_rad;
  const bool stalled =
      config_.stall_s > 0 && seconds(now_ns - progress_since_ns_) >= config_.stall_s;
  if (!hit && !stalled) return out;

  int side;
  if (hit) {
    // Turn to the more open forward side (the turn hold's choice too), else towards the goal;
    // the wall is then on the other side.
    const double left = range_towards(sonar, 0.6, 0.45, max_reading_age_s);
    const double right = range_towards(sonar, -0.6, 0.45, max_reading_age_s);
    const int turn = std::abs(left - right) >= 0.3 ? (left > right ? +1 : -1)
                                                   : (goal_bearing_rad >= 0 ? +1 : -1);
    side = -turn;
  } else {
    side = -last_stall_side_;
    last_stall_side_ = side;
  }
  start_follow(side, goal_distance_m, now_ns);
  std::snprintf(event, sizeof event,
                "%s: following the boundary with it on the %s (goal %.1f m away)",
                hit ? "way to the goal blocked" : "no progress towards the goal",
                side > 0 ? "left" : "right", goal_distance_m);
  out.event = event;
  out.wall_side = wall_side_;
  out.bearing_rad = virtual_bearing(sonar, max_reading_age_s);
  return out;
}

}  // namespace pmesh::fuzzy
