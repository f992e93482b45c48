#include "services/fuzzy_controller/controller_core.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "services/fuzzy_controller/robot_frame.h"

namespace pmesh::fuzzy {

namespace {

// A behaviour's transition joins the step's others ("" is none), for the log.
void add_event(std::string& events, const std::string& event) {
  if (!event.empty()) events += (events.empty() ? "" : "; ") + event;
}

}  // namespace

ControllerCore::ControllerCore(FuzzyEngine engine, ControllerConfig config)
    : engine_(std::move(engine)),
      config_(std::move(config)),
      fusion_(config_.fusion),
      safety_(config_.safety),
      watchdog_(config_.watchdog) {
  if (config_.goal && !engine_.seeks_goal())
    throw RuleBaseError(engine_.origin() +
                        ": a goal was given but the rule base has no 'goal_bearing' input (use a "
                        "goal-seeking rule base, e.g. pioneer_goal.fll)");
  if (!config_.goal && engine_.seeks_goal())
    throw RuleBaseError(
        engine_.origin() +
        ": the rule base seeks a goal ('goal_bearing' input) but no goal was given");
  if (config_.goal) goal_.emplace(*config_.goal);
  if (config_.boundary && config_.route)
    throw std::invalid_argument("boundary following and a planned route exclude each other");
  if (config_.goal && config_.boundary) boundary_.emplace(*config_.boundary);
  if (config_.goal && config_.route) route_.emplace(*config_.route);
  if (config_.follow_route && !config_.route)
    throw std::invalid_argument("following the route needs a planned route");
  if (route_ && config_.follow_route) {
    // The follower slows towards the emergency stop's distance and reads the echoes the rest of
    // the controller trusts: the same settings, not copies of their defaults.
    RouteFollowConfig c = *config_.follow_route;
    c.stop_front_m = config_.safety.emergency_stop_m;
    c.max_reading_age_s = config_.fusion.max_reading_age_s;
    follower_.emplace(c);
  }
  if (config_.door_pass && !config_.route)
    throw std::invalid_argument("the door pass needs a planned route");
  if (route_ && config_.door_pass) {
    DoorPassConfig c = *config_.door_pass;
    c.max_reading_age_s = config_.fusion.max_reading_age_s;
    door_pass_.emplace(c);
  }
  if (config_.crossing && !config_.goal)
    throw std::invalid_argument("the crossing guard needs goal mode (its odometry pose)");
  if (config_.crossing) crossing_.emplace(*config_.crossing);
  if (config_.give_way && !config_.goal)
    throw std::invalid_argument("giving way needs goal mode (its odometry pose)");
  if (config_.give_way) {
    GiveWayConfig c = *config_.give_way;
    c.max_reading_age_s = config_.fusion.max_reading_age_s;
    give_way_.emplace(c);
  }
  if (config_.arc_slip && !config_.goal)
    throw std::invalid_argument("the arc slip correction needs goal mode (its odometry pose)");
  if (config_.arc_slip) arc_slip_.emplace(*config_.arc_slip);
  // The crossing guard backs off only with the rear clear, which the turn clearance checks.
  if (config_.turn_clearance || config_.back_off_from_emergency || config_.crossing) {
    TurnClearanceConfig c = config_.turn_clearance.value_or(TurnClearanceConfig{});
    c.max_reading_age_s = config_.fusion.max_reading_age_s;
    turn_clearance_.emplace(c);
  }
}

void ControllerCore::on_odometry(const OdometrySnapshot& raw) {
  const OdometrySnapshot pose = arc_slip_ ? arc_slip_->apply(raw) : raw;
  odometry_ = pose;
  // Goal mode works in the map's frame: the odometry's, less the drift the route guide found.
  if (goal_) goal_->on_odometry(route_ ? route_->to_map(pose) : pose);
}

Decision ControllerCore::stop(std::string reason) {
  Decision d;
  d.mode = Mode::Stopped;
  d.reason = std::move(reason);
  return d;
}

std::optional<ControllerCore::IdleStop> ControllerCore::on_idle(int64_t now_ns) {
  const std::optional<StaleScan> stale = watchdog_.check(now_ns);
  if (!stale) return std::nullopt;
  char reason[64];
  std::snprintf(reason, sizeof reason, "no SonarScan for %.1f s", stale->silent_s);
  return IdleStop{stop(reason), stale->first};
}

Decision ControllerCore::step(const SonarSnapshot& sonar,
                              const std::optional<StereoSnapshot>& stereo, int64_t now_ns) {
  watchdog_.on_scan(now_ns);
  placed_echoes_.reset();
  Decision d;
  d.sonar_seq = sonar.seq;
  if (auto bad = safety_.check_scan(sonar, now_ns)) {
    d.mode = bad->mode;
    d.reason = std::move(bad->reason);
    return d;
  }
  d.inputs = fusion_.fuse(sonar, stereo, now_ns);
  d.stereo_seq = d.inputs.stereo_seq;
  if (auto missing = safety_.check_inputs(d.inputs)) {
    d.mode = missing->mode;
    d.reason = std::move(missing->reason);
    return d;
  }

  // The rule base sees the distances scaled (1: as measured); the turn hold and the emergency
  // stop keep the measured ones.
  const double ks = config_.side_scale, kf = config_.front_scale;
  EngineInputs inputs{ks * d.inputs.left_front.value_m, ks * d.inputs.right_front.value_m,
                      kf * d.inputs.front.value_m};
  goal_side_ = 0;
  if (goal_) {
    d.goal = goal_->view(now_ns);
    if (!d.goal) {
      d.mode = Mode::Stopped;
      d.reason = "goal mode: no fresh odometry pose";
      return d;
    }
    if (d.goal->reached) {
      goal_->mark_reached();
      char reason[80];
      std::snprintf(reason, sizeof reason, "goal reached (%.2f m away)", d.goal->distance_m);
      d.mode = Mode::Stopped;
      d.reason = reason;
      return d;
    }
    inputs.goal_bearing_rad = d.goal->bearing_rad;
    if (boundary_) {
      // Round a dead end the rule base steers by the follower's virtual bearing instead.
      const BoundaryStep b =
          boundary_->step(d.goal->bearing_rad, d.goal->distance_m, d.inputs.front.value_m, sonar,
                          config_.fusion.max_reading_age_s, now_ns);
      inputs.goal_bearing_rad = b.bearing_rad;
      d.boundary_side = b.wall_side;
      d.goal_event = b.event;
    }
    if (route_) {
      // view() said the pose is fresh, so there is one.
      const RouteStep r =
          route_->step(sonar, *goal_->pose(), {goal_->config().x_m, goal_->config().y_m}, now_ns);
      inputs.goal_bearing_rad = r.bearing_rad;
      d.goal_event = r.event;
      d.route = r;
      // The guide may have corrected the drift at this step.
      if (odometry_) goal_->on_odometry(route_->to_map(*odometry_));
    }
    goal_side_ = inputs.goal_bearing_rad >= 0 ? +1 : -1;
    d.goal_bearing_input_rad = inputs.goal_bearing_rad;
  }

  const auto start = std::chrono::steady_clock::now();
  EngineResult result = engine_.evaluate(inputs);
  d.inference_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  d.fuzzy_left_mps = result.left_mps;
  d.fuzzy_right_mps = result.right_mps;
  d.rules = std::move(result.rules);

  if (auto bad = safety_.check_output(d.fuzzy_left_mps, d.fuzzy_right_mps)) {
    d.mode = bad->mode;
    d.reason = std::move(bad->reason);
    return d;
  }
  if (auto emergency = safety_.check_emergency(sonar, config_.fusion.max_reading_age_s)) {
    d.mode = emergency->mode;
    d.reason = std::move(emergency->reason);
    // A door pass does not drive on after it: a frame that near says the door is elsewhere.
    if (door_pass_) {
      door_pass_->abort("the emergency stop fired", now_ns);
      add_event(d.goal_event, door_pass_->event());
    }
    if (config_.back_off_from_emergency && turn_clearance_->rear_clear(sonar)) {
      d.left_mps = d.right_mps = -turn_clearance_->config().reverse_mps;
      d.reason += "; backing off (the rear is clear)";
    }
    return d;
  }
  const bool stereo_front = d.inputs.front.source == Source::Stereo;
  d.mode = stereo_front ? Mode::Normal : Mode::Degraded;
  d.reason = stereo_front ? "front from stereo" : "front from forward sonars";
  if (!d.inputs.note.empty()) d.reason += ": " + d.inputs.note;
  if (d.boundary_side != 0) {
    char follow[96];
    std::snprintf(follow, sizeof follow, "; following the boundary on the %s (bearing %+.2f)",
                  d.boundary_side > 0 ? "left" : "right", d.goal_bearing_input_rad);
    d.reason += follow;
  }
  if (d.route) {
    char route[112];
    if (d.route->on_route)
      std::snprintf(route, sizeof route, "; route: waypoint (%.2f, %.2f), %.1f m to go",
                    d.route->waypoint.x_m, d.route->waypoint.y_m, d.route->route_left_m);
    else
      std::snprintf(route, sizeof route, "; no route in the sonar map: heading for the goal");
    d.reason += route;
  }
  d.left_mps = d.fuzzy_left_mps;
  d.right_mps = d.fuzzy_right_mps;
  if (give_way(d, sonar)) return d;
  if (guard_crossing(d, sonar, now_ns)) return d;
  if (pass_door(d, sonar, now_ns)) return d;
  if (follow_route(d, sonar, now_ns)) return d;
  if (wait_for_clear(d, now_ns)) return d;
  apply_turn_hold(d, sonar);
  apply_turn_clearance(d, sonar);
  return d;
}

void ControllerCore::apply_turn_clearance(Decision& d, const SonarSnapshot& sonar) {
  if (!config_.turn_clearance) return;
  const TurnHoldConfig& c = config_.turn_hold;
  const double forward = (d.left_mps + d.right_mps) / 2;
  const double turn = (d.right_mps - d.left_mps) / 2;
  // Only a tight turn sweeps the corners round (nearly) the centre: the inner wheels stand or
  // go back, so the robot pivots about a point within its track. Driving on, the rule base's
  // side inputs and the emergency stop guard the way.
  if (forward > std::abs(turn) || std::abs(turn) < c.min_turn_mps) return;
  const int wanted = turn > 0 ? +1 : -1;
  const TurnPlan plan = turn_clearance_->plan(sonar, wanted);
  switch (plan.action) {
    case TurnPlan::Action::Turn:
      if (plan.direction == wanted) return;
      std::swap(d.left_mps, d.right_mps);
      if (held_turn_ != 0) held_turn_ = plan.direction;
      d.reason += plan.direction > 0 ? "; a right turn would swing a corner into an echo: left"
                                     : "; a left turn would swing a corner into an echo: right";
      return;
    case TurnPlan::Action::Forward:
      d.left_mps = d.right_mps = turn_clearance_->config().reverse_mps;
      d.reason += "; the turn would swing the rear into an echo: moving forward first";
      return;
    case TurnPlan::Action::Reverse:
      d.left_mps = d.right_mps = -turn_clearance_->config().reverse_mps;
      d.reason += "; the turn would swing the front into an echo: backing off first";
      return;
    case TurnPlan::Action::Stand:
      d.left_mps = d.right_mps = 0;
      d.reason += "; boxed in (no turn clear, no room to move): standing";
      return;
  }
}

const std::vector<EchoPoint>& ControllerCore::placed_echoes(const SonarSnapshot& sonar,
                                                            const OdometrySnapshot& pose) {
  if (!placed_echoes_)
    placed_echoes_ = map_echo_points(sonar, config_.fusion.max_reading_age_s, route_->map(), pose);
  return *placed_echoes_;
}

std::vector<int> ControllerCore::echoes_on_route(const std::vector<EchoPoint>& echoes,
                                                 const OdometrySnapshot& pose, double near_m,
                                                 double ahead_m) const {
  // The echoes where the map explains them: a wall drawn beside the route stays beside it.
  const std::vector<RoutePoint>& points = route_->route().points;
  const size_t from = route_->nearest_point(pose).index;
  const RobotFrame frame(pose);
  std::vector<int> on;
  for (const EchoPoint& e : echoes) {
    const auto [x, y] = frame.to_odometry(e.x_m, e.y_m);
    double walked = 0;
    for (size_t k = from; k < points.size() && walked <= ahead_m; ++k) {
      if (k > from)
        walked += std::hypot(points[k].x_m - points[k - 1].x_m, points[k].y_m - points[k - 1].y_m);
      if (std::hypot(points[k].x_m - x, points[k].y_m - y) <= near_m) {
        on.push_back(e.sonar);
        break;
      }
    }
  }
  return on;
}

bool ControllerCore::give_way(Decision& d, const SonarSnapshot& sonar) {
  // Goal mode: step() has returned already when the pose was stale.
  if (!give_way_ || !odometry_) return false;
  // With a map: the echoes it explains are walls (the pose in the map's frame, as it was drawn).
  std::vector<int> explained;
  if (route_)
    if (const std::optional<OdometrySnapshot> pose = goal_->pose())
      for (const EchoPoint& e : placed_echoes(sonar, *pose))
        if (e.explained) explained.push_back(e.sonar);
  const std::optional<DriveCommand> c = give_way_->step(sonar, *odometry_, explained);
  add_event(d.goal_event, give_way_->event());
  if (!c) return false;
  take_wheels(d, c->left_mps, c->right_mps, "; " + c->reason);
  apply_turn_clearance(d, sonar);
  return true;
}

bool ControllerCore::guard_crossing(Decision& d, const SonarSnapshot& sonar, int64_t now_ns) {
  // Goal mode: step() has returned already when the pose was stale.
  if (!crossing_ || !odometry_) return false;
  // The way on: the route some metres ahead (the waypoint is near, and swings round every box).
  double way_bearing = d.goal_bearing_input_rad;
  std::optional<std::vector<int>> on_route;
  const std::optional<OdometrySnapshot> pose = goal_->pose();
  if (route_ && pose && route_->route().found) {
    const RoutePoint p = route_->point_along(*pose, config_.crossing->way_ahead_m,
                                             {goal_->config().x_m, goal_->config().y_m});
    way_bearing = std::remainder(std::atan2(p.y_m - pose->y_m, p.x_m - pose->x_m) - pose->theta_rad,
                                 2 * M_PI);
    // Only an idle guard asks which echoes lie on the route (what may begin a look).
    if (crossing_->phase() == CrossingGuard::Phase::Idle)
      on_route = echoes_on_route(placed_echoes(sonar, *pose), *pose, config_.crossing->on_route_m,
                                 config_.crossing->way_ahead_m);
  }
  const std::optional<DriveCommand> g = crossing_->step(
      sonar, *odometry_, way_bearing, turn_clearance_->rear_clear(sonar), now_ns, on_route);
  add_event(d.goal_event, crossing_->event());
  if (!g) return false;
  take_wheels(d, g->left_mps, g->right_mps, "; " + g->reason);
  return true;
}

bool ControllerCore::follow_route(Decision& d, const SonarSnapshot& sonar, int64_t now_ns) {
  // A route through what the map holds for a wall is followed too: the map may have painted a
  // doorway shut, and the path check below sees what is really ahead.
  if (!follower_ || !d.route || !d.route->on_route) return false;
  // The echoes where the map explains them (a door frame at a cone's edge is not in the way),
  // which needs the pose the map was drawn from.
  const std::optional<OdometrySnapshot>& pose = goal_->pose();
  const FollowStep f =
      follower_->step(d.route->bearing_rad, d.inputs.front.value_m,
                      pose ? placed_echoes(sonar, *pose)
                           : axis_echo_points(sonar, follower_->config().max_reading_age_s),
                      now_ns);
  if (!f.driving) {
    d.reason += "; the rule base decides: " + f.reason;
    return false;
  }
  take_wheels(d, f.left_mps, f.right_mps, "; following the route: " + f.reason);
  apply_turn_clearance(d, sonar);
  return true;
}

bool ControllerCore::pass_door(Decision& d, const SonarSnapshot& sonar, int64_t now_ns) {
  if (!door_pass_ || !d.route) return false;
  // view() said the pose is fresh, so there is one; it is in the map's frame.
  const OdometrySnapshot& pose = *goal_->pose();
  static const std::vector<RoutePoint> kNoRoute;
  const bool on_route = d.route->on_route;
  const std::optional<DriveCommand> c = door_pass_->step(
      pose, route_->map(), on_route ? route_->route().points : kNoRoute,
      on_route ? route_->nearest_point(pose).index : 0, sonar, placed_echoes(sonar, pose), now_ns);
  add_event(d.goal_event, door_pass_->event());
  if (!c) return false;
  take_wheels(d, c->left_mps, c->right_mps, "; " + c->reason);
  apply_turn_clearance(d, sonar);
  return true;
}

void ControllerCore::take_wheels(Decision& d, double left_mps, double right_mps,
                                 const std::string& reason) {
  d.left_mps = left_mps;
  d.right_mps = right_mps;
  d.reason += reason;
  // The turn hold's and the wait's blockages end: the behaviour decides while it acts.
  held_turn_ = 0;
  blocked_since_ns_ = -1;
}

bool ControllerCore::wait_for_clear(Decision& d, int64_t now_ns) {
  if (!goal_ || !d.goal || config_.wait_when_blocked_s <= 0) return false;
  const TurnHoldConfig& c = config_.turn_hold;
  const double front = d.inputs.front.value_m;
  if (front >= c.release_front_m) blocked_since_ns_ = -1;  // open again: the next blockage waits
  const bool blocked = front < c.blocked_front_m;
  if (!blocked || held_turn_ != 0) return false;
  const bool goal_ahead = std::abs(d.goal->bearing_rad) <= config_.wait_goal_ahead_rad;
  const double near_side = 0.5;  // the rule bases' "near" ends there
  const bool sides_open =
      d.inputs.left_front.value_m >= near_side && d.inputs.right_front.value_m >= near_side;
  if (!goal_ahead || !sides_open) return false;
  if (blocked_since_ns_ < 0) blocked_since_ns_ = now_ns;
  const double waited = static_cast<double>(now_ns - blocked_since_ns_) * 1e-9;
  if (waited >= config_.wait_when_blocked_s) return false;
  d.left_mps = 0;
  d.right_mps = 0;
  char why[96];
  std::snprintf(why, sizeof why,
                "; front blocked, goal ahead: waiting %.1f of %.1f s for it to clear", waited,
                config_.wait_when_blocked_s);
  d.reason += why;
  return true;
}

int ControllerCore::more_open_side(const SonarSnapshot& sonar) const {
  const TurnHoldConfig& c = config_.turn_hold;
  // No echo counts as the sonar's range.
  auto nearest = [&](const std::vector<int>& group) {
    return std::min(sonar.max_range_m,
                    nearest_echo_m(sonar, group, config_.fusion.max_reading_age_s));
  };
  const double left = nearest(c.left_forward_sonars);
  const double right = nearest(c.right_forward_sonars);
  if (left > right + c.split_margin_m) return +1;
  if (right > left + c.split_margin_m) return -1;
  return c.preferred_direction >= 0 ? +1 : -1;
}

void ControllerCore::apply_turn_hold(Decision& d, const SonarSnapshot& sonar) {
  const TurnHoldConfig& c = config_.turn_hold;
  const double front = d.inputs.front.value_m;
  if (!c.enabled || front >= c.release_front_m) {
    held_turn_ = 0;
    return;
  }
  const bool blocked = front < c.blocked_front_m;
  if (!blocked && held_turn_ == 0) return;

  const double forward = (d.left_mps + d.right_mps) / 2;
  const double turn = (d.right_mps - d.left_mps) / 2;
  const int engine_turn = std::abs(turn) >= c.min_turn_mps ? (turn > 0 ? +1 : -1) : 0;
  const double left = d.inputs.left_front.value_m;
  const double right = d.inputs.right_front.value_m;
  const bool sides_differ = std::abs(left - right) >= c.side_tie_m;
  const int away_from_nearer = left > right ? +1 : -1;
  if (sides_differ && engine_turn == away_from_nearer) {
    // The sides clearly differ and the rule base turns decisively away from the nearer one.
    // (A decisive turn towards the nearer side is the tie-break of blended rules: not taken.)
    held_turn_ = engine_turn;
  } else if (held_turn_ == 0) {
    // Start of a blockage: away from the nearer side, else towards the more open forward
    // sonars, else the preferred way.
    held_turn_ = sides_differ                                     ? away_from_nearer
                 : (goal_side_ != 0 && config_.turn_towards_goal) ? goal_side_
                                                                  : more_open_side(sonar);
  }
  const char* way = held_turn_ > 0 ? "left" : "right";
  if (engine_turn == held_turn_) return;
  // Any other turn the other way, however slight, is mirrored: no drifting back.
  if (turn * held_turn_ < -c.mirror_turn_mps) {
    std::swap(d.left_mps, d.right_mps);
    d.reason += std::string("; front blocked: keeping the ") + way + " turn (mirrored)";
    return;
  }
  // Stalled (neither driving on nor turning) with the front not open again: turn in place.
  if (forward > c.max_forward_mps) return;
  d.left_mps = -held_turn_ * c.turn_mps;
  d.right_mps = held_turn_ * c.turn_mps;
  d.reason += std::string("; front blocked, rules undecided: holding the ") + way + " turn";
}

}  // namespace pmesh::fuzzy
