// ControllerCore: one controller step without DDS: fuse the sensors into the three inputs, run
// the fuzzy engine, apply the safety policy and the turn hold, and say what was decided and why.
//
// Turn hold (the hysteresis that keeps the robot from dithering when the front is blocked):
// three inputs cannot say on which side of the robot a frontal obstacle lies, so with the two
// sides alike the rule base can only turn its preferred way (left) or, where rules blend, cancel
// out. The core therefore holds one turn direction while the front is blocked
// (front < blocked_front_m) until it is open again (front >= release_front_m):
//   - when the sides differ by side_tie_m or more and the rule base turns decisively away from
//     the nearer side, its direction is taken (a decisive turn towards the nearer side is the
//     left tie-break of blended rules, and is not);
//   - otherwise, at the start of a blockage, away from the nearer side when the sides differ,
//     else towards the side whose forward sonars (2, 3 vs 4, 5) read farther, else the preferred
//     direction;
//   - any other output turning the other way is mirrored (left and right swapped: by the rule
//     base's symmetry, its answer for the mirrored situation), and a stalled output (neither
//     driving on nor turning) becomes a turn in place at turn_mps.
// The rule base alone decides whenever the front is open.
//
// Options, all off by default (the published controller has none): goal mode's boundary
// following (BoundaryFollower) or planned route (RouteGuide), which only change the rule base's
// goal_bearing input, and driving along that route while its way is clear (RouteFollower); the
// turn clearance (TurnClearance), which checks every tight turn against
// the whole sonar ring last; backing off from an emergency stop with the rear clear; waiting for
// a mover to cross the path (CrossingGuard), which takes the wheels before all of these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "services/fuzzy_controller/arc_slip.h"
#include "services/fuzzy_controller/boundary_follower.h"
#include "services/fuzzy_controller/crossing_guard.h"
#include "services/fuzzy_controller/door_pass.h"
#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/fuzzy_engine.h"
#include "services/fuzzy_controller/give_way.h"
#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/input_fusion.h"
#include "services/fuzzy_controller/route_follower.h"
#include "services/fuzzy_controller/route_guide.h"
#include "services/fuzzy_controller/safety_policy.h"
#include "services/fuzzy_controller/scan_watchdog.h"
#include "services/fuzzy_controller/sensor_snapshot.h"
#include "services/fuzzy_controller/turn_clearance.h"

namespace pmesh::fuzzy {

struct TurnHoldConfig {
  bool enabled = true;
  double blocked_front_m = 0.7;    // front nearer than this: blocked, commit to a direction
  double release_front_m = 0.9;    // front at least this: open again, the commitment ends
  double side_tie_m = 0.1;         // sides closer than this to each other are alike
  double min_turn_mps = 0.06;      // |right - left| / 2 at least this is a decisive turn
  double mirror_turn_mps = 0.005;  // a turn the other way beyond this is mirrored
  double max_forward_mps = 0.06;   // (left + right) / 2 above this is driving on, not stuck
  double turn_mps = 0.2;           // wheel speed of the held turn in place
  int preferred_direction = +1;    // +1 left (counter-clockwise), -1 right
  std::vector<int> left_forward_sonars{2, 3};  // which way is more open at the front
  std::vector<int> right_forward_sonars{4, 5};
  double split_margin_m = 0.1;
};

struct ControllerConfig {
  // The side distances (left_front, right_front) and the front one are multiplied by these
  // before the rule base sees them (1: the published controller). Above 1 the robot acts as if
  // obstacles were farther: it goes closer to them and into narrower gaps, with the turn hold
  // and the emergency stop (on measured distances) as the guards. An experiment's knob for what
  // the membership functions' widths cost (the avoidance benchmark).
  double side_scale = 1.0;
  double front_scale = 1.0;
  FusionConfig fusion;
  SafetyConfig safety;
  TurnHoldConfig turn_hold;
  ScanWatchdogConfig watchdog;
  // Goal-seeking mode (an extension, not the published controller): the rule base must have the
  // goal_bearing input. Without an odometry pose (or with a stale one) the robot stops; within
  // reach of the goal it stops for good ("goal reached"). With turn_towards_goal, a blockage
  // with both sides alike is turned towards the goal's side, not the preferred one.
  std::optional<GoalConfig> goal;
  bool turn_towards_goal = true;
  // Goal mode only, 0 = off: with the front blocked, the goal ahead (within wait_goal_ahead_rad)
  // and neither side near, first stand still up to this long for the front to clear (a person
  // crossing the robot's path goes on; a wall does not, and the turn hold then turns as usual).
  double wait_when_blocked_s = 0;
  double wait_goal_ahead_rad = 0.6;
  // Goal mode only, off unless given: boundary following out of dead ends (BoundaryFollower).
  // Off by default because the avoidance benchmark found it no better than the rule base alone
  // (services/fuzzy_controller/README.md gives the figures).
  std::optional<BoundaryFollowConfig> boundary;
  // Goal mode only, off unless given: the rule base steers for a waypoint on a route planned
  // through the sonar map (RouteGuide) instead of for the goal itself. Not with `boundary`.
  std::optional<RouteGuideConfig> route;
  // Goal mode with `route` only, off unless given: while the way ahead is clear, drive along the
  // route instead of handing the rule base its bearing (RouteFollower); the rule base decides
  // whenever an echo lies in the path.
  std::optional<RouteFollowConfig> follow_route;
  // Goal mode with `route` only, off unless given: a gap of 0.6-0.8 m on the route is
  // driven through squarely, from a point on its axis (DoorPass), before the follower decides.
  std::optional<DoorPassConfig> door_pass;
  // Off unless given: before any turn in place, check with the whole sonar ring that it would not
  // swing a corner into something beside the robot (TurnClearance); if it would, turn the other
  // way, back off, or stand.
  std::optional<TurnClearanceConfig> turn_clearance;
  // Off unless set: stopped by the emergency stop, back off at turn_clearance's reverse_mps while
  // the rear sonars read clear, instead of standing until something moves (the published stop
  // holds still, which leaves a robot that came too near a wall stuck there).
  bool back_off_from_emergency = false;
  // Goal mode only, off unless given: stop and look at an echo that appears in the path, and wait
  // for a mover to cross before driving on (CrossingGuard).
  std::optional<CrossingGuardConfig> crossing;
  // Goal mode only, off unless given: step aside for a mover coming down the way towards the
  // robot, and stand until it has passed (GiveWay).
  std::optional<GiveWayConfig> give_way;
  // Goal mode only, off unless given: shift every odometry pose by the skid steer's sideways slide
  // in arcs (ArcSlipCorrection) before the goal, the map and the guard read it.
  std::optional<ArcSlipConfig> arc_slip;
};

struct Decision {
  uint64_t sonar_seq = 0;
  std::optional<GoalView> goal;  // goal-seeking mode: where the goal was at this step
  int boundary_side = 0;         // goal mode, following a boundary: +1 wall on the left, -1 right
  double goal_bearing_input_rad = 0;  // goal mode: the rule base's goal_bearing input
  std::string goal_event;             // goal mode: a boundary-following or route transition, or ""
  std::optional<RouteStep> route;     // goal mode with a planned route: this step's waypoint
  uint64_t stereo_seq = 0;
  FusedInputs inputs;
  double fuzzy_left_mps = 0;  // the engine's output (0 when it did not run)
  double fuzzy_right_mps = 0;
  double left_mps = 0;  // what to command
  double right_mps = 0;
  Mode mode = Mode::Stopped;
  std::string reason;
  double inference_time_s = 0;
  std::vector<RuleFiring> rules;  // every rule's activation (empty when the engine did not run)
};

class ControllerCore {
 public:
  ControllerCore(FuzzyEngine engine, ControllerConfig config = {});

  // One step at `now_ns` for a new scan and the latest stereo result (if any).
  Decision step(const SonarSnapshot& sonar, const std::optional<StereoSnapshot>& stereo,
                int64_t now_ns);

  // The latest odometry pose (goal-seeking mode; ignored otherwise).
  void on_odometry(const OdometrySnapshot& pose);
  bool goal_reached() const { return goal_ && goal_->reached(); }

  // A stop decided outside a step (no scan yet, shutdown).
  static Decision stop(std::string reason);

  // The stale-sonar rule (ScanWatchdog): start() when the service starts, on_idle(now) whenever
  // the loop wakes without a scan (at the latest at idle_deadline_ns()); a stop decision when no
  // scan came for too long, repeated while the silence lasts. Every step() counts as a scan.
  void start(int64_t now_ns) { watchdog_.start(now_ns); }
  struct IdleStop {
    Decision decision;
    bool first = false;  // the first stop of this silence
  };
  std::optional<IdleStop> on_idle(int64_t now_ns);
  int64_t idle_deadline_ns() const { return watchdog_.deadline_ns(); }

  const ControllerConfig& config() const { return config_; }
  // Goal mode with a planned route: the guide (its map and route), for pictures; else null.
  const RouteGuide* route_guide() const { return route_ ? &*route_ : nullptr; }
  const ArcSlipCorrection* arc_slip() const { return arc_slip_ ? &*arc_slip_ : nullptr; }
  // Goal mode: the latest pose in the map's frame (the odometry's, less the drift --map-localize
  // found), if any came.
  std::optional<OdometrySnapshot> pose() const {
    return goal_ ? goal_->pose() : std::optional<OdometrySnapshot>{};
  }
  FuzzyEngine& engine() { return engine_; }

 private:
  void apply_turn_hold(Decision& d, const SonarSnapshot& sonar);
  void apply_turn_clearance(Decision& d, const SonarSnapshot& sonar);
  int more_open_side(const SonarSnapshot& sonar) const;

  FuzzyEngine engine_;
  ControllerConfig config_;
  InputFusion fusion_;
  SafetyPolicy safety_;
  ScanWatchdog watchdog_;
  std::optional<GoalTracker> goal_;
  std::optional<BoundaryFollower> boundary_;  // goal mode with config_.boundary
  std::optional<RouteGuide> route_;           // goal mode with config_.route
  std::optional<RouteFollower> follower_;     // goal mode with config_.follow_route
  std::optional<DoorPass> door_pass_;         // goal mode with config_.door_pass
  std::optional<TurnClearance> turn_clearance_;
  std::optional<CrossingGuard> crossing_;      // goal mode with config_.crossing
  std::optional<GiveWay> give_way_;            // goal mode with config_.give_way
  std::optional<ArcSlipCorrection> arc_slip_;  // goal mode with config_.arc_slip
  std::optional<OdometrySnapshot> odometry_;   // the latest odometry pose (arc slip corrected)
  int goal_side_ = 0;  // where the goal lies at this step: +1 left, -1 right, 0 no goal
  bool wait_for_clear(Decision& d, int64_t now_ns);
  bool follow_route(Decision& d, const SonarSnapshot& sonar, int64_t now_ns);
  bool pass_door(Decision& d, const SonarSnapshot& sonar, int64_t now_ns);
  // A behaviour (guard, door pass, follower) drives this step instead of the rule base.
  void take_wheels(Decision& d, double left_mps, double right_mps, const std::string& reason);
  bool guard_crossing(Decision& d, const SonarSnapshot& sonar, int64_t now_ns);
  bool give_way(Decision& d, const SonarSnapshot& sonar);
  // The scan's echoes placed where the sonar map explains them (map_echo_points), worked out at
  // most once a step: the crossing guard and the route follower both read them.
  const std::vector<EchoPoint>& placed_echoes(const SonarSnapshot& sonar,
                                              const OdometrySnapshot& pose);
  // The transducers whose echo (of `echoes`) lies within near_m of the planned route's next
  // ahead_m.
  std::vector<int> echoes_on_route(const std::vector<EchoPoint>& echoes,
                                   const OdometrySnapshot& pose, double near_m,
                                   double ahead_m) const;
  std::optional<std::vector<EchoPoint>> placed_echoes_;  // this step's; reset by step()

  int64_t blocked_since_ns_ = -1;  // goal-mode wait: when this blockage began; -1 none
  int held_turn_ = 0;  // the committed direction while blocked: +1 left, -1 right, 0 none
};

}  // namespace pmesh::fuzzy
