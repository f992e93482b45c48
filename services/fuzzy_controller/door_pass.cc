#include "services/fuzzy_controller/door_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pmesh::fuzzy {

namespace {

double seconds(int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

// How far from (x, y) along the unit direction (dx, dy) the first obstacle cell lies, sampled
// every half cell up to max_m; nullopt when none does (or the map ends first).
std::optional<double> first_obstacle(const SonarMap& map, double x, double y, double dx, double dy,
                                     double max_m) {
  const double step = map.cell_m() / 2;
  for (double t = 0; t <= max_m; t += step) {
    int ix = 0, iy = 0;
    if (!map.cell_of(x + t * dx, y + t * dy, ix, iy)) return std::nullopt;
    if (map.occupied(ix, iy)) return t;
  }
  return std::nullopt;
}

// Whether the obstacle goes on past a hit at `at_m` along the ray: `share` of the samples of the
// next wall_m are obstacle cells. A doorway's frames go on as a wall, along the line; two walls
// met at a corner are crossed by it and left behind within a cell or two (the sonar draws only
// the surfaces it sees).
bool goes_on(const SonarMap& map, double x, double y, double dx, double dy, double at_m,
             double wall_m, double share) {
  const double step = map.cell_m() / 2;
  int samples = 0, occupied = 0;
  for (double t = at_m + step; t <= at_m + wall_m; t += step) {
    int ix = 0, iy = 0;
    ++samples;
    if (map.cell_of(x + t * dx, y + t * dy, ix, iy) && map.occupied(ix, iy)) ++occupied;
  }
  return samples > 0 && occupied >= share * samples;
}

// The narrowest line through route point p with an obstacle on both sides within search_m, as a
// gap: a point in the doorway sees the frames along the wall's line, which is the line of least
// width through it, whatever the slant at which the route crosses the doorway.
std::optional<Doorway> gap_at(const SonarMap& map, RoutePoint p, const DoorPassConfig& c) {
  std::optional<Doorway> best;
  constexpr int kDirections = 36;  // 5 degrees apart
  for (int k = 0; k < kDirections; ++k) {
    const double angle = M_PI * k / kDirections;
    const double ux = std::cos(angle), uy = std::sin(angle);
    const auto a = first_obstacle(map, p.x_m, p.y_m, ux, uy, c.search_m);
    if (!a) continue;
    const auto b = first_obstacle(map, p.x_m, p.y_m, -ux, -uy, c.search_m);
    if (!b || (best && *a + *b >= best->width_m)) continue;
    if (!goes_on(map, p.x_m, p.y_m, ux, uy, *a, c.wall_m, c.wall_share) ||
        !goes_on(map, p.x_m, p.y_m, -ux, -uy, *b, c.wall_m, c.wall_share))
      continue;
    Doorway door;
    door.width_m = *a + *b;
    door.middle = {p.x_m + ux * (*a - *b) / 2, p.y_m + uy * (*a - *b) / 2};
    door.axis_x = uy;  // the wall's normal (oriented by the caller)
    door.axis_y = -ux;
    best = door;
  }
  return best;
}

// The wall's line through a gap, fitted to the obstacle cells beside it: the stubs of wall either
// side, beyond the frames and near the line of least width. That line alone comes out up to 15
// degrees off a wall whose cells the sonar drew a cell or two thick, and the robot would then
// meet the door at that slant. The fit is the principal axis of the stubs' cells. It also tells
// a doorway from a gap between clutter: a wall's two stubs lie on one line (within
// wall_spread_m), two boxes' faces or a box and a wall do not, and the benchmark's rooms showed
// that squaring up to those, in a map that had them 0.1-0.2 m off, made the robot touch their
// sides. nullopt: not a doorway in a wall.
std::optional<Doorway> fit_wall(const SonarMap& map, Doorway door, const DoorPassConfig& c) {
  const double ux = -door.axis_y, uy = door.axis_x;  // along the wall
  const double half = door.width_m / 2, reach = half + c.wall_m + 0.1;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (!map.cell_of(door.middle.x_m - reach, door.middle.y_m - reach, x0, y0) ||
      !map.cell_of(door.middle.x_m + reach, door.middle.y_m + reach, x1, y1))
    return std::nullopt;
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int sides[2] = {0, 0};
  for (int ix = x0; ix <= x1; ++ix)
    for (int iy = y0; iy <= y1; ++iy) {
      if (!map.occupied(ix, iy)) continue;
      const double dx = map.x_of(ix) - door.middle.x_m, dy = map.y_of(iy) - door.middle.y_m;
      const double along = dx * ux + dy * uy, off = -dx * uy + dy * ux;
      if (std::abs(along) < half - 0.05 || std::abs(along) > reach || std::abs(off) > 0.3) continue;
      ++sides[along > 0 ? 1 : 0];
      n += 1;
      sx += dx, sy += dy, sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
    }
  if (sides[0] < 3 || sides[1] < 3) return std::nullopt;
  const double cxx = sxx / n - (sx / n) * (sx / n), cyy = syy / n - (sy / n) * (sy / n);
  const double cxy = sxy / n - (sx / n) * (sy / n);
  const double angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  // The spread across the line: the smaller eigenvalue of the cells' covariance.
  const double mean = (cxx + cyy) / 2, diff = std::hypot((cxx - cyy) / 2, cxy);
  if (std::sqrt(std::max(0.0, mean - diff)) > c.wall_spread_m) return std::nullopt;
  double wx = std::cos(angle), wy = std::sin(angle);
  if (wx * ux + wy * uy < 0) wx = -wx, wy = -wy;
  if (wx * ux + wy * uy < std::cos(20 * M_PI / 180)) return std::nullopt;
  door.axis_x = wy;
  door.axis_y = -wx;
  return door;
}

// Whether the sonars have seen through the gap: the cells beyond its middle, along the axis, are
// free in the map. Beams through a doorway carve the room behind it free; a hole in a wall the
// sonars drew as dotted cells has only unknown cells behind it, and squaring up to one costs
// seconds for nothing (in replays of the benchmark's doorways worlds, most of the gaps the pass
// turned back at lay 0.5-3 m from any real door).
bool seen_through(const SonarMap& map, const Doorway& door, const DoorPassConfig& c) {
  int free = 0;
  for (const double t : {0.25, 0.35, 0.45}) {
    int ix = 0, iy = 0;
    if (map.cell_of(door.middle.x_m + t * door.axis_x, door.middle.y_m + t * door.axis_y, ix, iy) &&
        map.log_odds(ix, iy) < c.seen_free_below)
      ++free;
  }
  return free >= 2;
}

}  // namespace

std::optional<Doorway> find_doorway(const SonarMap& map, const std::vector<RoutePoint>& route,
                                    size_t from, const DoorPassConfig& config) {
  std::optional<Doorway> best;
  double walked = 0;
  for (size_t k = from; k < route.size() && walked <= config.look_ahead_m; ++k) {
    if (k > from)
      walked += std::hypot(route[k].x_m - route[k - 1].x_m, route[k].y_m - route[k - 1].y_m);
    // The route's way over a few cells (one 8-connected step is 45 degrees coarse).
    const RoutePoint& back = route[k >= 2 ? k - 2 : 0];
    const RoutePoint& on = route[std::min(k + 2, route.size() - 1)];
    const double length = std::hypot(on.x_m - back.x_m, on.y_m - back.y_m);
    if (length < 1e-6) continue;
    std::optional<Doorway> gap = gap_at(map, route[k], config);
    if (!gap || gap->width_m >= config.narrow_m || gap->width_m < config.min_width_m) continue;
    gap = fit_wall(map, *gap, config);
    if (!gap) continue;
    // The axis the route's way through.
    if (gap->axis_x * (on.x_m - back.x_m) + gap->axis_y * (on.y_m - back.y_m) < 0) {
      gap->axis_x = -gap->axis_x;
      gap->axis_y = -gap->axis_y;
    }
    if (!seen_through(map, *gap, config)) continue;
    if (!best || gap->width_m < best->width_m) best = gap;
  }
  return best;
}

DoorPass::InDoor DoorPass::in_door(const OdometrySnapshot& pose) const {
  const double dx = pose.x_m - door_.middle.x_m, dy = pose.y_m - door_.middle.y_m;
  InDoor r;
  r.along_m = dx * door_.axis_x + dy * door_.axis_y;
  r.across_m = -dx * door_.axis_y + dy * door_.axis_x;
  r.heading_rad = std::remainder(pose.theta_rad - std::atan2(door_.axis_y, door_.axis_x), 2 * M_PI);
  return r;
}

std::optional<DriveCommand> DoorPass::step(const OdometrySnapshot& pose, const SonarMap& map,
                                           const std::vector<RoutePoint>& route, size_t nearest,
                                           const SonarSnapshot& sonar,
                                           const std::vector<EchoPoint>& echoes, int64_t now_ns) {
  event_.clear();
  if (stage_ != Stage::Idle && seconds(now_ns - started_ns_) > config_.max_s)
    return give_up("the pass took too long", now_ns);
  switch (stage_) {
    case Stage::Idle:
      return begin(pose, map, route, nearest, sonar, echoes, now_ns);
    case Stage::Approach:
      return approach(pose, sonar, echoes, now_ns);
    case Stage::Align:
      return align(pose, sonar, echoes, now_ns);
    case Stage::Pass:
      return pass(pose, sonar, now_ns);
  }
  return std::nullopt;
}

std::optional<DriveCommand> DoorPass::begin(const OdometrySnapshot& pose, const SonarMap& map,
                                            const std::vector<RoutePoint>& route, size_t nearest,
                                            const SonarSnapshot& sonar,
                                            const std::vector<EchoPoint>& echoes, int64_t now_ns) {
  std::erase_if(left_alone_, [&](const LeftAlone& l) { return l.until_ns <= now_ns; });
  if (route.empty()) return std::nullopt;
  const std::optional<Doorway> door = find_doorway(map, route, nearest, config_);
  if (!door) return std::nullopt;
  for (const LeftAlone& l : left_alone_)
    if (std::hypot(l.middle.x_m - door->middle.x_m, l.middle.y_m - door->middle.y_m) < 0.4)
      return std::nullopt;
  door_ = *door;
  const InDoor r = in_door(pose);
  if (r.along_m > -config_.start_min_m) return std::nullopt;  // too near to square up, or past
  if (std::abs(r.across_m) > config_.start_max_off_m) return std::nullopt;
  started_ns_ = now_ns;
  shifts_ = 0;
  restart_progress();
  char why[160];
  std::snprintf(why, sizeof why,
                "door pass: a %.2f m gap %.2f m ahead, %.2f m off its axis (its middle at %.2f, "
                "%.2f)",
                door_.width_m, -r.along_m, r.across_m, door_.middle.x_m, door_.middle.y_m);
  event_ = why;
  if (std::abs(r.across_m) <= config_.position_tolerance_m) {
    stage_ = Stage::Align;
    return align(pose, sonar, echoes, now_ns);
  }
  // The point on the axis approach_m before the middle; a robot nearly on the axis and nearer
  // than that already steps sideways onto it instead.
  target_along_m_ = std::abs(r.across_m) <= config_.sidestep_m
                        ? std::max(r.along_m, -config_.approach_m)
                        : -config_.approach_m;
  target_across_m_ = 0;
  stage_ = Stage::Approach;
  return approach(pose, sonar, echoes, now_ns);
}

std::optional<DriveCommand> DoorPass::approach(const OdometrySnapshot& pose,
                                               const SonarSnapshot& sonar,
                                               const std::vector<EchoPoint>& echoes,
                                               int64_t now_ns) {
  const InDoor r = in_door(pose);
  const double dx = target_along_m_ - r.along_m, dy = target_across_m_ - r.across_m;
  const double distance = std::hypot(dx, dy);
  const double bearing = std::remainder(std::atan2(dy, dx) - r.heading_rad, 2 * M_PI);
  // There, or just past it (the bearing swings round at the last centimetres).
  if (distance <= config_.position_tolerance_m ||
      (distance < 3 * config_.position_tolerance_m && std::abs(bearing) > M_PI / 2)) {
    stage_ = Stage::Align;
    restart_progress();
    return align(pose, sonar, echoes, now_ns);
  }
  // Turning and driving measure progress differently: each starts its own.
  const bool turning = std::abs(bearing) > 0.35;
  if (turning != approach_turning_) restart_progress();
  approach_turning_ = turning;
  if (turning) {
    if (stalled(-0.3 * std::abs(bearing), now_ns))
      return give_up("turning towards the door's axis stalled", now_ns);
    return turn_towards(bearing, "door pass: turning towards the door's axis");
  }
  const PathStrip strip{config_.half_length_m, config_.half_width_m,
                        config_.half_width_m + config_.strip_margin_m,
                        config_.half_length_m + distance};
  if (blocked_ahead(sonar) || echo_in_strip(echoes, bearing, strip) >= 0)
    return give_up("something is in the way to the door's axis", now_ns);
  if (stalled(-distance, now_ns)) return give_up("the way to the door's axis stalled", now_ns);
  const double v = std::min(config_.approach_mps, 0.05 + 0.6 * distance);
  const double w = std::clamp(0.3 * bearing, -0.1, 0.1);
  return DriveCommand{v - w, v + w, "door pass: driving to the door's axis"};
}

std::optional<DriveCommand> DoorPass::align(const OdometrySnapshot& pose,
                                            const SonarSnapshot& sonar,
                                            const std::vector<EchoPoint>& echoes, int64_t now_ns) {
  const InDoor r = in_door(pose);
  const double error = -r.heading_rad;
  if (std::abs(error) <= config_.align_rad) return confirm(r, pose, sonar, echoes, now_ns);
  if (stalled(-0.3 * std::abs(error), now_ns))
    return give_up("squaring up to the door stalled", now_ns);
  return turn_towards(error, "door pass: squaring up to the door");
}

std::optional<DriveCommand> DoorPass::confirm(const InDoor& r, const OdometrySnapshot& pose,
                                              const SonarSnapshot& sonar,
                                              const std::vector<EchoPoint>& echoes,
                                              int64_t now_ns) {
  // Square to the door, the two middle sonars look through it where the map has it: their
  // cones reach 0.24 m either side of the axis at the wall from approach_m before it. One that
  // sees the wall instead says the opening lies more to the other side (the map's cells are
  // 0.1 m, and it was drawn from a drifting pose).
  const double to_wall = -r.along_m - config_.sonar_ahead_m;
  auto sees_through = [&](int index) {
    return nearest(sonar, {index}) > to_wall + config_.see_through_m;  // no echo: through
  };
  const bool left = sees_through(config_.ahead_sonars.front());
  const bool right = sees_through(config_.ahead_sonars.back());
  if (left && right) {
    stage_ = Stage::Pass;
    restart_progress();
    event_ += (event_.empty() ? "" : "; ") + std::string("door pass: square to the door: through");
    return pass(pose, sonar, now_ns);
  }
  if (!left && !right) return give_up("the middle sonars see no opening", now_ns);
  if (shifts_ >= config_.max_shifts)
    return give_up("the opening is not where the map has it", now_ns);
  const int side = left ? +1 : -1;
  door_.middle.x_m -= side * config_.shift_m * door_.axis_y;
  door_.middle.y_m += side * config_.shift_m * door_.axis_x;
  ++shifts_;
  target_along_m_ = r.along_m;
  target_across_m_ = 0;
  stage_ = Stage::Approach;
  restart_progress();
  char why[112];
  std::snprintf(why, sizeof why, "door pass: sonar %d sees the wall: the opening %.2f m to the %s",
                left ? config_.ahead_sonars.back() : config_.ahead_sonars.front(), config_.shift_m,
                left ? "left" : "right");
  event_ += (event_.empty() ? "" : "; ") + std::string(why);
  return approach(pose, sonar, echoes, now_ns);
}

std::optional<DriveCommand> DoorPass::pass(const OdometrySnapshot& pose, const SonarSnapshot& sonar,
                                           int64_t now_ns) {
  const InDoor r = in_door(pose);
  if (r.along_m >= config_.beyond_m) {
    left_alone_.push_back({door_.middle, now_ns + static_cast<int64_t>(config_.retry_s * 1e9)});
    stage_ = Stage::Idle;
    event_ = "door pass: through the door";
    return std::nullopt;
  }
  if (blocked_ahead(sonar)) return give_up("something is in the doorway", now_ns);
  if (stalled(r.along_m, now_ns)) return give_up("driving through stalled", now_ns);
  // Hold the axis: a heading back towards it, in proportion to the offset; and away from a frame
  // that the diagonal sonars find near on one side (the axis is only as good as the map).
  double wanted = -config_.axis_gain * r.across_m;
  const double left = nearest(sonar, config_.left_sonars),
               right = nearest(sonar, config_.right_sonars);
  if (std::min(left, right) < config_.frame_near_m) wanted += config_.frame_gain * (left - right);
  wanted = std::clamp(wanted, -0.3, 0.3);
  const double w =
      std::clamp(config_.heading_gain * std::remainder(wanted - r.heading_rad, 2 * M_PI),
                 -config_.max_turn_mps, config_.max_turn_mps);
  char why[96];
  std::snprintf(why, sizeof why, "door pass: through the door (%+.2f m off its axis)", r.across_m);
  return DriveCommand{config_.pass_mps - w, config_.pass_mps + w, why};
}

void DoorPass::abort(const std::string& why, int64_t now_ns) {
  event_.clear();
  if (stage_ != Stage::Idle) give_up(why, now_ns);
}

std::optional<DriveCommand> DoorPass::give_up(const std::string& why, int64_t now_ns) {
  left_alone_.push_back({door_.middle, now_ns + static_cast<int64_t>(config_.retry_s * 1e9)});
  stage_ = Stage::Idle;
  event_ += (event_.empty() ? "" : "; ") + ("door pass: " + why + ": handing back");
  return std::nullopt;
}

DriveCommand DoorPass::turn_towards(double error_rad, const char* why) const {
  return turn_on_the_spot(error_rad, config_.turn_mps, 0.3, why);
}

double DoorPass::nearest(const SonarSnapshot& sonar, const std::vector<int>& group) const {
  return nearest_echo_m(sonar, group, config_.max_reading_age_s);
}

bool DoorPass::blocked_ahead(const SonarSnapshot& sonar) const {
  return nearest(sonar, config_.ahead_sonars) < config_.blocked_m;
}

void DoorPass::restart_progress() {
  best_progress_m_ = -std::numeric_limits<double>::infinity();
}

bool DoorPass::stalled(double progress_m, int64_t now_ns) {
  if (progress_m > best_progress_m_ + 0.03) {
    best_progress_m_ = progress_m;
    progress_ns_ = now_ns;
    return false;
  }
  return seconds(now_ns - progress_ns_) > config_.stall_s;
}

}  // namespace pmesh::fuzzy
