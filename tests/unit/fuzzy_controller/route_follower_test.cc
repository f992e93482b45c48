// RouteFollower (goal mode's --follow-route): it drives to the waypoint while no echo lies in the
// body's path, slower as the front nears, turns on the spot to a waypoint far aside, leaves the
// wheels to the rule base for a while when something is in the way, and lets the core take a
// centred doorway the rule base turns away from.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/echo_points.h"
#include "services/fuzzy_controller/route_follower.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::kNow;
using testing::ring;

constexpr std::array<double, 8> kClear = {5, 5, 5, 5, 5, 5, 5, 5};
// Standing centred in a 0.8 m doorway's frame (0.15 m beside the body): the side sonars see the
// frame at 0.15 m, sonars 1 and 6 at 0.31 m and 2 and 5 at 0.45 m (at their cones' outer edges);
// the way through is open.
constexpr std::array<double, 8> kDoorway = {0.15, 0.31, 0.45, 5, 5, 0.45, 0.31, 0.15};

constexpr double kOpen = 5.0;  // the front distance with nothing ahead

TEST(RouteFollower, DrivesStraightToAWaypointAheadAndTurnsOnTheSpotToOneFarAside) {
  RouteFollower follower;
  const FollowStep ahead = follower.step(0, kOpen, ring(kClear, kClear), kNow);
  ASSERT_TRUE(ahead.driving) << ahead.reason;
  EXPECT_DOUBLE_EQ(ahead.left_mps, follower.config().cruise_mps);
  EXPECT_DOUBLE_EQ(ahead.right_mps, follower.config().cruise_mps);

  const FollowStep left = follower.step(0.4, kOpen, ring(kClear, kClear), kNow);
  ASSERT_TRUE(left.driving);
  EXPECT_GT(left.right_mps, left.left_mps);  // bending left
  EXPECT_GT(left.left_mps, 0);               // while driving on

  const FollowStep behind = follower.step(-2.0, kOpen, ring(kClear, kClear), kNow);
  ASSERT_TRUE(behind.driving);
  EXPECT_GT(behind.left_mps, 0);  // turning right on the spot
  EXPECT_DOUBLE_EQ(behind.left_mps, -behind.right_mps);

  // Nearer the front, slower: 0.6 x (0.45 - 0.25) m/s in a doorway.
  const FollowStep doorway = follower.step(0, 0.45, ring(kDoorway, kClear), kNow);
  ASSERT_TRUE(doorway.driving) << doorway.reason;
  EXPECT_NEAR(doorway.left_mps, 0.12, 1e-9);
  EXPECT_NEAR(doorway.right_mps, 0.12, 1e-9);
}

TEST(RouteFollower, AnEchoInThePathHandsTheStepBackButOneBesideOrBehindDoesNot) {
  RouteFollower follower;
  std::array<double, 8> front = kClear;
  front[3] = 0.4;  // its axis point 0.64 m ahead, 0.1 m left of the heading: in the path
  EXPECT_EQ(follower.blocking_sonar(ring(front, kClear)), 3);
  const FollowStep blocked = follower.step(0, kOpen, ring(front, kClear), kNow);
  EXPECT_FALSE(blocked.driving);
  EXPECT_NE(blocked.reason.find("sonar 3"), std::string::npos) << blocked.reason;
  // The rule base keeps the wheels for yield_s, even with the path clear again.
  const int64_t yield_ns = static_cast<int64_t>(follower.config().yield_s * 1e9);
  EXPECT_FALSE(follower.step(0, kOpen, ring(kClear, kClear), kNow + yield_ns / 2).driving);
  EXPECT_TRUE(follower.step(0, kOpen, ring(kClear, kClear), kNow + yield_ns).driving);

  front[3] = 0.6;  // 0.84 m ahead: beyond the strip (0.26 + 0.5 m)
  EXPECT_EQ(follower.blocking_sonar(ring(front, kClear)), -1);
  EXPECT_EQ(follower.blocking_sonar(ring(kDoorway, kClear)), -1);  // the frame is beside the path
  std::array<double, 8> rear = kClear;
  rear[4] = 0.1;  // sonar 12, straight behind
  EXPECT_EQ(follower.blocking_sonar(ring(kClear, rear)), -1);

  // Sonar 5 (30 degrees right) at 0.5 m: its axis point (0.66, -0.33) is beside the path straight
  // ahead, but in the one towards a waypoint 0.5 rad to the right.
  front = kClear;
  front[5] = 0.5;
  EXPECT_EQ(follower.blocking_sonar(ring(front, kClear), 0), -1);
  EXPECT_EQ(follower.blocking_sonar(ring(front, kClear), -0.5), 5);
  EXPECT_EQ(follower.blocking_sonar(ring(front, kClear), +0.5), -1);
  RouteFollower towards_it;
  EXPECT_FALSE(towards_it.step(-0.5, kOpen, ring(front, kClear), kNow).driving);

  // Sonar 3 at 0.4 m (in the path ahead, as above) with the waypoint 0.5 rad to the right: the
  // strip towards it is clear (the point lies 0.39 m beside it), so the robot faces the waypoint on
  // the spot instead of handing back, as at a narrow doorway met at a slant.
  front = kClear;
  front[3] = 0.4;
  EXPECT_EQ(follower.blocking_sonar(ring(front, kClear), -0.5), -1);
  RouteFollower slanted;
  const FollowStep facing = slanted.step(-0.5, kOpen, ring(front, kClear), kNow);
  ASSERT_TRUE(facing.driving) << facing.reason;
  EXPECT_GT(facing.left_mps, 0);  // turning right on the spot
  EXPECT_DOUBLE_EQ(facing.left_mps, -facing.right_mps);
  EXPECT_NE(facing.reason.find("sonar 3 echoes in the path ahead, not towards the waypoint"),
            std::string::npos)
      << facing.reason;
  // Facing it, the strip ahead is the clear one: it drives on.
  EXPECT_TRUE(slanted.step(0, kOpen, ring(kClear, kClear), kNow).driving);
  // A waypoint nearly ahead (the two strips nearly one): the rule base decides, as before.
  RouteFollower nearly_ahead;
  EXPECT_FALSE(nearly_ahead.step(-0.05, kOpen, ring(front, kClear), kNow).driving);

  // Only fresh echoes count.
  front = kClear;
  front[3] = 0.4;
  SonarSnapshot stale = ring(front, kClear);
  stale.readings[3].age_s = 2.0;
  EXPECT_EQ(follower.blocking_sonar(stale), -1);
}

TEST(RouteFollower, TakingTurnsAtOnePlaceDoublesTheRuleBasesSpellAndATurnIsNotMadeIntoAnEcho) {
  RouteFollower follower;
  const RouteFollowConfig& c = follower.config();
  std::array<double, 8> front = kClear;
  front[3] = 0.4;  // in the path ahead
  const SonarSnapshot blocked = ring(front, kClear), clear = ring(kClear, kClear);
  auto at = [](double s) { return kNow + static_cast<int64_t>(s * 1e9); };
  EXPECT_FALSE(follower.step(0, kOpen, blocked, at(0)).driving);  // yields 2 s
  EXPECT_TRUE(follower.step(0, kOpen, clear, at(2.0)).driving);
  EXPECT_FALSE(follower.step(0, kOpen, blocked, at(3.0)).driving);  // 1 s of driving: 4 s
  EXPECT_FALSE(follower.step(0, kOpen, clear, at(6.5)).driving);
  EXPECT_TRUE(follower.step(0, kOpen, clear, at(7.0)).driving);
  // A settled spell (settled_spell_s of driving) starts again at yield_s.
  EXPECT_TRUE(follower.step(0, kOpen, clear, at(7.0 + c.settled_spell_s)).driving);
  EXPECT_FALSE(follower.step(0, kOpen, blocked, at(7.0 + c.settled_spell_s)).driving);
  EXPECT_TRUE(follower.step(0, kOpen, clear, at(7.0 + c.settled_spell_s + c.yield_s)).driving);

  // The waypoint far to the right (on the spot), with sonar 7 (the right side) echoing at 0.3 m:
  // no turn into it. Nothing ahead matters for a turn on the spot.
  RouteFollower turning;
  std::array<double, 8> right_side = kClear;
  right_side[7] = 0.3;
  const FollowStep into = turning.step(-1.5, kOpen, ring(right_side, kClear), kNow);
  EXPECT_FALSE(into.driving);
  EXPECT_NE(into.reason.find("sonar 7 echoes in the path towards the waypoint"), std::string::npos)
      << into.reason;
  RouteFollower ahead_only;
  EXPECT_TRUE(ahead_only.step(-1.5, kOpen, blocked, kNow).driving);
}

ControllerCore route_core(bool follow, double emergency_stop_m = SafetyConfig{}.emergency_stop_m) {
  ControllerConfig config;
  config.goal = GoalConfig{4, 0};
  config.route = RouteGuideConfig{};
  if (follow) config.follow_route = RouteFollowConfig{};
  config.safety.emergency_stop_m = emergency_stop_m;
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config);
  core.on_odometry({kNow, 0, 0, 0});
  return core;
}

// Sonar 2 (30 degrees left) echoing off a door frame at its cone's outer edge: on the axis the
// echo lies in the body's path, where the map explains it (the frame drawn already) it does not.
// The robot stands at (1, 2) facing +y, so the frames' turns are exercised too.
TEST(EchoPoints, AnEchoTheMapExplainsLiesOnTheDrawnCellAndOneItDoesNotOnItsAxis) {
  const OdometrySnapshot pose{kNow, 1.0, 2.0, M_PI / 2};
  auto to_map = [&](double x, double y) { return std::pair{pose.x_m - y, pose.y_m + x}; };
  SonarMap map;
  const auto [fx, fy] = to_map(0.44, 0.30);  // the frame, beside the left front corner
  int cx, cy;
  ASSERT_TRUE(map.cell_of(fx, fy, cx, cy));
  map.set_log_odds(cx, cy, 3);
  // The cell's centre in the robot frame, and sonar 2's range to it.
  const double px = map.y_of(cy) - pose.y_m, py = pose.x_m - map.x_of(cx);
  const double tx = 0.227, ty = 0.079;  // sonar 2's transducer
  const double off = std::abs(std::atan2(py - ty, px - tx) - 30 * M_PI / 180);
  ASSERT_LT(off, 15 * M_PI / 180);  // inside its cone
  std::array<double, 8> front = kClear;
  front[2] = std::hypot(px - tx, py - ty);
  front[6] = 1.0;  // sonar 6: an echo nothing drawn explains
  const SonarSnapshot scan = ring(front, kClear);

  const std::vector<EchoPoint> axis = axis_echo_points(scan, 1.0);
  const std::vector<EchoPoint> placed = map_echo_points(scan, 1.0, map, pose);
  ASSERT_EQ(axis.size(), 2u);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_EQ(placed[0].sonar, 2);
  EXPECT_TRUE(placed[0].explained);
  EXPECT_NEAR(placed[0].x_m, px, 1e-9);
  EXPECT_NEAR(placed[0].y_m, py, 1e-9);
  EXPECT_EQ(placed[1].sonar, 6);
  EXPECT_FALSE(placed[1].explained);
  EXPECT_NEAR(placed[1].x_m, axis[1].x_m, 1e-9);
  EXPECT_NEAR(placed[1].y_m, axis[1].y_m, 1e-9);

  const RouteFollower follower;
  EXPECT_EQ(follower.blocking_sonar(axis), 2);
  EXPECT_EQ(follower.blocking_sonar(placed), -1);
}

TEST(RouteFollowerCore, TheFollowerTakesTheDoorwayTheRuleBaseTurnsAwayFrom) {
  ControllerCore steered = route_core(false);
  const Decision rules = steered.step(ring(kDoorway, kClear), std::nullopt, kNow);
  ASSERT_TRUE(rules.route && rules.route->on_route) << rules.reason;
  // The premise: with the frame near on both sides, the rule base does not drive through.
  EXPECT_LT(rules.left_mps + rules.right_mps, 0.3) << rules.reason;

  ControllerCore followed = route_core(true);
  const Decision drive = followed.step(ring(kDoorway, kClear), std::nullopt, kNow);
  // On through it, slowly (the frame's 0.45 m is the front distance).
  EXPECT_GT(drive.left_mps, 0.08) << drive.reason;
  EXPECT_NEAR(drive.left_mps, drive.right_mps, 0.05);
  EXPECT_NE(drive.reason.find("following the route"), std::string::npos) << drive.reason;

  // A person stepping into the doorway: the rule base decides again.
  std::array<double, 8> stepped_in = kDoorway;
  stepped_in[4] = 0.4;
  const Decision yield = followed.step(ring(stepped_in, kClear), std::nullopt, kNow + 100'000'000);
  EXPECT_NE(yield.reason.find("the rule base decides: sonar 4"), std::string::npos) << yield.reason;
  EXPECT_LT(yield.left_mps + yield.right_mps, 0.3) << yield.reason;
}

TEST(RouteFollowerCore, TheFollowerSlowsTowardsTheControllersOwnEmergencyStop) {
  ControllerCore standard = route_core(true);
  const Decision at_025 = standard.step(ring(kDoorway, kClear), std::nullopt, kNow);
  ControllerCore cautious = route_core(true, 0.35);  // a stop still below the frame's 0.45 m
  const Decision at_035 = cautious.step(ring(kDoorway, kClear), std::nullopt, kNow);
  ASSERT_NE(at_035.reason.find("following the route"), std::string::npos) << at_035.reason;
  // 0.6 x (front - stop): 0.1 m nearer the stop, 0.06 m/s slower.
  EXPECT_NEAR(at_025.left_mps - at_035.left_mps, 0.06, 1e-6) << at_035.reason;
}

TEST(RouteFollowerCore, FollowingNeedsAPlannedRoute) {
  ControllerConfig config;
  config.goal = GoalConfig{4, 0};
  config.follow_route = RouteFollowConfig{};
  EXPECT_THROW(ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmesh::fuzzy
