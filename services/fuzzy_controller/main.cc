// fuzzy-controller: the fuzzy obstacle-avoidance controller as a mesh service, or, with --eval,
// a rule-base checker that needs no DDS.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "idl/service/common_options.h"
#include "idl/service/data_files.h"
#include "idl/service/service_context.h"
#include "idl/validation/cli_checks.h"
#include "services/fuzzy_controller/controller_service.h"
#include "services/fuzzy_controller/evaluation_report.h"
#include "services/fuzzy_controller/fuzzy_engine.h"

namespace {

using pmesh::validation::checked;
using pmesh::validation::Range;

// The accepted ranges, also in the README's flag table.
constexpr Range kSonarIndex = Range::closed(0, 31);
constexpr Range kDistance = Range::closed(0, 1000, "m");
constexpr Range kAge = Range::above(0, 60, "s");

int evaluate(const std::string& rules, const std::vector<double>& values, double bearing_deg) {
  try {
    pmesh::fuzzy::FuzzyEngine engine = pmesh::fuzzy::FuzzyEngine::from_file(rules);
    pmesh::fuzzy::EngineInputs inputs{values[0], values[1], values[2]};
    inputs.goal_bearing_rad = bearing_deg * M_PI / 180;
    std::cout << pmesh::fuzzy::format_evaluation(engine, inputs, engine.evaluate(inputs));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzzy-controller: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  pmesh::CommonOptions common;
  pmesh::fuzzy::ServiceConfig config;
  auto& fusion = config.controller.fusion;
  auto& safety = config.controller.safety;
  auto& hold = config.controller.turn_hold;
  std::string rules = "pioneer_avoid.fll";
  std::vector<double> eval;
  std::string preferred = "left";
  bool no_stereo = false;
  bool no_turn_hold = false;
  std::vector<double> goal;
  double eval_bearing = 0;
  std::vector<double> goal_origin;
  double goal_radius = 0.3;

  CLI::App app{
      "fuzzy-controller: fuzzy obstacle avoidance from sonar and stereo distances to wheel speeds"};
  pmesh::add_common_options(app, common, "fuzzy-controller");
  app.add_option("--rules", rules,
                 "FLL rule base (a name alone is looked up in the shipped rule bases)")
      ->capture_default_str();
  app.add_option("--eval", eval,
                 "evaluate the rule base for LEFT RIGHT FRONT (metres) and exit, without DDS")
      ->expected(3)
      ->check(checked(kDistance));
  app.add_option("--left-sonars", fusion.left_sonars, "sonars whose minimum is left_front")
      ->check(checked(kSonarIndex))
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--right-sonars", fusion.right_sonars, "sonars whose minimum is right_front")
      ->check(checked(kSonarIndex))
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--front-sonars", fusion.front_sonars,
                 "sonars whose minimum is front without stereo")
      ->check(checked(kSonarIndex))
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--max-reading-age", fusion.max_reading_age_s,
                 "sonar readings older than this are ignored, s")
      ->check(checked(kAge))
      ->capture_default_str();
  app.add_option("--stereo-max-age", fusion.stereo_max_age_s,
                 "stereo results older than this are stale, s")
      ->check(checked(kAge))
      ->capture_default_str();
  app.add_option("--front-path-half-width", fusion.front_path_half_width_m,
                 "sonar front: only echoes that can lie within this distance of the robot's axis, "
                 "m (0: all)")
      ->check(checked(Range::closed(0, 10, "m")))
      ->capture_default_str();
  app.add_option("--blind-zone", fusion.stereo_blind_zone_m, "the camera's blind zone, m")
      ->check(checked(Range::closed(0, 5, "m")))
      ->capture_default_str();
  app.add_flag("--no-stereo", no_stereo, "sonar only: do not read StereoObstacle");
  app.add_option("--stereo-robot", config.stereo_robot,
                 "key of the StereoObstacle samples (default: --robot)");
  app.add_option("--emergency-stop", safety.emergency_stop_m,
                 "emergency-stop distance on the forward sonars, m")
      ->check(checked(Range::closed(0.1, 5, "m")))
      ->capture_default_str();
  app.add_option("--emergency-sonars", safety.emergency_sonars, "sonars the emergency stop watches")
      ->check(checked(kSonarIndex))
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--scan-timeout", config.scan_timeout_s,
                 "no SonarScan for this long stops the robot, s")
      ->check(checked(Range::above(0, 10, "s")))
      ->capture_default_str();
  app.add_option("--preferred-turn", preferred, "turn-hold direction before any decisive turn")
      ->check(CLI::IsMember({"left", "right"}))
      ->capture_default_str();
  app.add_flag("--no-turn-hold", no_turn_hold,
               "do not hold the turn when the rules cancel out with the front blocked");
  app.add_option("--goal", goal,
                 "goal-seeking mode (not the published controller): the goal X,Y in metres, in "
                 "the odometry frame (or the world frame with --goal-origin); the rule base "
                 "defaults to pioneer_goal.fll")
      ->expected(2)
      ->delimiter(',')
      ->check(checked(Range::closed(-1e4, 1e4, "m")));
  app.add_option("--goal-origin", goal_origin,
                 "X,Y,THETA_DEG: the world pose of the odometry origin (the robot's start pose), "
                 "when --goal is in world coordinates (ignored without --goal)")
      ->expected(3)
      ->delimiter(',')
      ->check(checked(Range::closed(-1e4, 1e4)));
  app.add_option("--eval-goal-bearing", eval_bearing,
                 "with --eval and a goal-seeking rule base: the bearing to the goal, degrees, "
                 "left positive")
      ->check(checked(Range::closed(-180, 180, "degrees")))
      ->capture_default_str();
  app.add_option("--wait-when-blocked", config.controller.wait_when_blocked_s,
                 "goal mode: with the front blocked, the goal ahead and the sides open, stand "
                 "still up to this long for the way to clear before turning, s (0: never)")
      ->check(checked(Range::closed(0, 60, "s")))
      ->capture_default_str();
  pmesh::fuzzy::BoundaryFollowConfig boundary;
  bool boundary_follow = false;
  app.add_flag("--boundary-follow", boundary_follow,
               "goal mode: follow obstacle boundaries out of dead ends (Bug-style; off by default, "
               "see the README for what it does and does not gain)");
  bool stall_only = false;
  app.add_flag("--boundary-stall-only", stall_only,
               "goal mode: follow a boundary only after a stall, not where the way ahead is "
               "blocked");
  app.add_option("--boundary-stall", boundary.stall_s,
                 "goal mode: follow a boundary after this long without 0.3 m of progress "
                 "towards the goal, s (0: only when the way ahead is blocked)")
      ->check(checked(Range::closed(0, 600, "s")))
      ->capture_default_str();
  app.add_option("--boundary-wall-distance", boundary.wall_distance_m,
                 "goal mode: keep a followed boundary this far at the side, m")
      ->check(checked(Range::closed(0.3, 2, "m")))
      ->capture_default_str();
  app.add_option("--boundary-max-follow", boundary.max_follow_s,
                 "goal mode: give a boundary up after following it this long, s")
      ->check(checked(Range::closed(5, 3600, "s")))
      ->capture_default_str();
  pmesh::fuzzy::RouteGuideConfig route;
  bool plan_route = false;
  app.add_flag("--plan-route", plan_route,
               "goal mode: steer for a waypoint on a route planned through a map drawn from the "
               "sonars, instead of for the goal itself (off by default; see the README)");
  app.add_option("--route-clearance", route.planner.clearance_m,
                 "goal mode with --plan-route: plan no nearer an obstacle than this, m")
      ->check(checked(Range::closed(0.15, 1, "m")))
      ->capture_default_str();
  app.add_option("--route-lookahead", route.lookahead_m,
                 "goal mode with --plan-route: the waypoint is this far along the route, m")
      ->check(checked(Range::closed(0.2, 5, "m")))
      ->capture_default_str();
  bool map_localize = false;
  app.add_flag("--map-localize", map_localize,
               "goal mode with --plan-route: correct the odometry's sideways drift by trying each "
               "half second's sonar readings against the map at sideways offsets of the pose (off "
               "by default; see the README)");
  bool follow_route = false;
  app.add_flag("--follow-route", follow_route,
               "goal mode with --plan-route: drive along the route while no echo lies in the "
               "path ahead, instead of only steering the rule base by it (off by default)");
  pmesh::fuzzy::RouteFollowConfig follow;
  bool door_pass = false;
  app.add_flag("--door-pass", door_pass,
               "goal mode with --plan-route: drive through a 0.6-0.8 m gap on the route "
               "squarely, from a point on its axis (off by default; see the README)");
  app.add_option("--follow-cruise", follow.cruise_mps,
                 "with --follow-route: the forward speed along a clear route, m/s")
      ->check(checked(Range::closed(0.05, 0.7, "m/s")))
      ->capture_default_str();
  app.add_option(
         "--follow-slow-gain", follow.slow_gain,
         "with --follow-route: forward speed at most this times (front - the emergency stop's "
         "distance), 1/s")
      ->check(checked(Range::closed(0.1, 5, "1/s")))
      ->capture_default_str();
  app.add_option("--follow-hand-back", follow.yield_s,
                 "with --follow-route: an echo in the path gives the rule base the wheels this "
                 "long, s")
      ->check(checked(Range::closed(0.1, 60, "s")))
      ->capture_default_str();
  app.add_option("--follow-max-hand-back", follow.max_yield_s,
                 "with --follow-route: hand-backs in quick succession double up to this, s")
      ->check(checked(Range::closed(0.1, 600, "s")))
      ->capture_default_str();
  app.add_option("--map-dump", config.map_dump_dir,
                 "with --plan-route: write the sonar map and the route as a picture (PPM) into "
                 "this directory every --map-dump-every seconds and at shutdown")
      ->check(CLI::ExistingDirectory);
  app.add_option("--map-dump-every", config.map_dump_every_s,
                 "with --map-dump: seconds between two pictures, s")
      ->check(checked(Range::closed(0.5, 600, "s")))
      ->capture_default_str();
  bool turn_clearance = false;
  app.add_flag("--turn-clearance", turn_clearance,
               "check with the whole sonar ring that a turn in place would not swing a corner "
               "into something beside the robot; turn the other way, back off or stand if it "
               "would (off by default: the published controller has no such check)");
  app.add_flag("--back-off", config.controller.back_off_from_emergency,
               "stopped by the emergency stop, back off slowly while the rear sonars read clear "
               "(off by default: the published emergency stop stands still)");
  bool crossing_guard = false;
  app.add_flag("--crossing-guard", crossing_guard,
               "goal mode: when an echo appears in the path, stand and look whether it moves; wait "
               "for a mover to cross, stepping aside for room, then cross behind it (off by "
               "default: the published controller treats every echo alike)");
  bool give_way = false;
  app.add_flag("--give-way", give_way,
               "goal mode: when an echo ahead comes nearer at a walker's pace (a person coming "
               "down the way), step to the side with more room and stand until it has passed "
               "(off by default: the published controller treats every echo alike)");
  double arc_slip_ahead = 0;
  app.add_option("--odometry-arc-slip", arc_slip_ahead,
                 "goal mode: in arcs the skid steer turns about a point this far ahead of its "
                 "centre; shift the odometry's pose by the sideways slide that leaves (0.09 fits "
                 "the simulated P3-AT; 0, the default: the pose as the firmware reckons it), m")
      ->check(checked(Range::closed(-0.5, 0.5, "m")))
      ->capture_default_str();
  pmesh::fuzzy::CrossingGuardConfig crossing;
  app.add_option("--crossing-walker-speed", crossing.walker_mps,
                 "with --crossing-guard: the speed a mover is assumed to walk at when the guard "
                 "reckons whether there is time to cross behind it, m/s")
      ->check(checked(Range::closed(0.1, 3, "m/s")))
      ->capture_default_str();
  app.add_option("--side-scale", config.controller.side_scale,
                 "multiply left_front and right_front by this before the rule base (1: the "
                 "published controller; above 1 it passes nearer obstacles, into narrower gaps)")
      ->check(checked(Range::closed(0.5, 3, "")))
      ->capture_default_str();
  app.add_option("--front-scale", config.controller.front_scale,
                 "multiply front by this before the rule base (1: the published controller)")
      ->check(checked(Range::closed(0.5, 3, "")))
      ->capture_default_str();
  app.add_option("--goal-radius", goal_radius, "the goal is reached within this distance, m")
      ->check(checked(Range::closed(0.05, 10, "m")))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  // A goal-mode option without --goal is refused, naming the option.
  auto lacks_goal = [&](bool asked, const char* option) {
    if (!asked || !goal.empty()) return false;
    std::fprintf(stderr, "fuzzy-controller: %s needs --goal X,Y (goal mode)\n", option);
    return true;
  };
  boundary.on_hit = !stall_only;
  const size_t boundary_tuning =
      app.count("--boundary-stall-only") + app.count("--boundary-stall") +
      app.count("--boundary-wall-distance") + app.count("--boundary-max-follow");
  if (!boundary_follow && boundary_tuning > 0) {
    std::fprintf(stderr, "fuzzy-controller: the --boundary-* settings need --boundary-follow\n");
    return 2;
  }
  if (lacks_goal(boundary_follow, "--boundary-follow")) return 2;
  if (boundary_follow) config.controller.boundary = boundary;
  const size_t route_tuning = app.count("--route-clearance") + app.count("--route-lookahead");
  if (!plan_route && route_tuning > 0) {
    std::fprintf(stderr, "fuzzy-controller: the --route-* settings need --plan-route\n");
    return 2;
  }
  if (lacks_goal(plan_route, "--plan-route")) return 2;
  if (plan_route && boundary_follow) {
    std::fprintf(stderr,
                 "fuzzy-controller: --plan-route and --boundary-follow exclude each other\n");
    return 2;
  }
  if (map_localize && !plan_route) {
    std::fprintf(stderr, "fuzzy-controller: --map-localize needs --plan-route\n");
    return 2;
  }
  if (map_localize) route.localize = pmesh::fuzzy::MapMatchConfig{};
  if (plan_route) config.controller.route = route;
  if (!plan_route && app.count("--map-dump") + app.count("--map-dump-every") > 0) {
    std::fprintf(stderr, "fuzzy-controller: --map-dump and --map-dump-every need --plan-route\n");
    return 2;
  }
  if (app.count("--map-dump-every") > 0 && app.count("--map-dump") == 0) {
    std::fprintf(stderr, "fuzzy-controller: --map-dump-every needs --map-dump DIR\n");
    return 2;
  }
  if (follow_route && !plan_route) {
    std::fprintf(stderr, "fuzzy-controller: --follow-route needs --plan-route\n");
    return 2;
  }
  const size_t follow_tuning = app.count("--follow-cruise") + app.count("--follow-slow-gain") +
                               app.count("--follow-hand-back") +
                               app.count("--follow-max-hand-back");
  if (!follow_route && follow_tuning > 0) {
    std::fprintf(stderr, "fuzzy-controller: the --follow-* settings need --follow-route\n");
    return 2;
  }
  if (follow.max_yield_s < follow.yield_s) {
    std::fprintf(stderr,
                 "fuzzy-controller: --follow-max-hand-back %g is below --follow-hand-back %g\n",
                 follow.max_yield_s, follow.yield_s);
    return 2;
  }
  if (follow_route) config.controller.follow_route = follow;
  if (door_pass && !plan_route) {
    std::fprintf(stderr, "fuzzy-controller: --door-pass needs --plan-route\n");
    return 2;
  }
  if (door_pass) config.controller.door_pass = pmesh::fuzzy::DoorPassConfig{};
  if (!crossing_guard && app.count("--crossing-walker-speed") > 0) {
    std::fprintf(stderr, "fuzzy-controller: --crossing-walker-speed needs --crossing-guard\n");
    return 2;
  }
  if (lacks_goal(crossing_guard, "--crossing-guard")) return 2;
  if (crossing_guard) config.controller.crossing = crossing;
  if (lacks_goal(give_way, "--give-way")) return 2;
  if (give_way) config.controller.give_way = pmesh::fuzzy::GiveWayConfig{};
  if (lacks_goal(arc_slip_ahead != 0, "--odometry-arc-slip")) return 2;
  if (arc_slip_ahead != 0) config.controller.arc_slip = pmesh::fuzzy::ArcSlipConfig{arc_slip_ahead};
  if (turn_clearance) config.controller.turn_clearance = pmesh::fuzzy::TurnClearanceConfig{};
  if (!goal.empty()) {
    pmesh::fuzzy::GoalConfig g;
    g.x_m = goal[0];
    g.y_m = goal[1];
    if (!goal_origin.empty()) {
      // World to odometry frame: relative to the start pose, turned by minus its heading.
      const double th = goal_origin[2] * M_PI / 180;
      const double dx = goal[0] - goal_origin[0], dy = goal[1] - goal_origin[1];
      g.x_m = std::cos(th) * dx + std::sin(th) * dy;
      g.y_m = -std::sin(th) * dx + std::cos(th) * dy;
    }
    g.reach_m = goal_radius;
    config.controller.goal = g;
    if (app.count("--rules") == 0) rules = "pioneer_goal.fll";
  }
  if (safety.emergency_sonars.empty()) {
    // An empty list would switch the emergency stop off.
    std::fprintf(stderr, "fuzzy-controller: --emergency-sonars: give at least one sonar\n");
    return 2;
  }
  try {
    rules = pmesh::resolve_data_file(rules, "rules", "--rules").string();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzzy-controller: %s\n", e.what());
    return 2;
  }

  if (!eval.empty()) return evaluate(rules, eval, eval_bearing);

  config.use_stereo = !no_stereo;
  hold.enabled = !no_turn_hold;
  hold.preferred_direction = preferred == "left" ? +1 : -1;
  return pmesh::run_service("fuzzy-controller", common, [&](pmesh::ServiceContext& ctx) {
    pmesh::fuzzy::FuzzyControllerService service(ctx, config,
                                                 pmesh::fuzzy::FuzzyEngine::from_file(rules));
    return service.run();
  });
}
