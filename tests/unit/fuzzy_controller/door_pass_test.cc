// DoorPass (goal mode's --door-pass): it finds a narrow gap on the route in the sonar map, drives
// a robot that meets it at a slant to a point on its axis, squares up and drives through on the
// axis; it hands back when something stands in the doorway and leaves that door alone a while.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/door_pass.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::kNow;
using testing::ring;

constexpr std::array<double, 8> kClear = {5, 5, 5, 5, 5, 5, 5, 5};

// A wall one cell thick along x = 2.05 (the map's cell centres are at odd multiples of 0.05 m)
// across y in [-3, 3], with a gap of `width_m` centred on y = 0.3.
SonarMap wall_with_gap(double width_m, bool seen_through = true) {
  SonarMap map;
  for (double y = -3; y <= 3; y += 0.05) {
    int ix = 0, iy = 0;
    if (std::abs(y - 0.3) >= width_m / 2) {
      if (map.cell_of(2.05, y, ix, iy)) map.set_log_odds(ix, iy, 3.0f);
      continue;
    }
    // The sonars' beams through the gap carved the first metre behind it free.
    for (double x = 2.15; seen_through && x < 3.1; x += 0.1)
      if (map.cell_of(x, y, ix, iy)) map.set_log_odds(ix, iy, -1.2f);
  }
  return map;
}

// A route from (0, -0.4) through the gap at a slant, in 0.1 m steps.
std::vector<RoutePoint> slanted_route() {
  std::vector<RoutePoint> route;
  for (double t = 0; t <= 1.0001; t += 0.025)
    route.push_back({4.0 * t, -0.4 + 1.4 * t});
  return route;
}

// The route's point nearest the pose, as RouteGuide::nearest_point gives it.
size_t nearest(const std::vector<RoutePoint>& route, const OdometrySnapshot& pose) {
  size_t best = 0;
  for (size_t k = 1; k < route.size(); ++k)
    if (std::hypot(route[k].x_m - pose.x_m, route[k].y_m - pose.y_m) <
        std::hypot(route[best].x_m - pose.x_m, route[best].y_m - pose.y_m))
      best = k;
  return best;
}

TEST(FindDoorway, FindsTheNarrowGapOnTheRouteItsMiddleAndTheWallsNormal) {
  const SonarMap map = wall_with_gap(0.7);
  const std::optional<Doorway> door = find_doorway(map, slanted_route(), 5, DoorPassConfig{});
  ASSERT_TRUE(door.has_value());
  // As good as the map's 0.1 m cells.
  EXPECT_NEAR(door->width_m, 0.7, 0.1);
  EXPECT_NEAR(door->middle.x_m, 2.05, 0.06);
  EXPECT_NEAR(door->middle.y_m, 0.3, 0.06);
  EXPECT_NEAR(door->axis_x, 1.0, 0.01);  // square to the wall, the route's way, not its slant
  EXPECT_NEAR(door->axis_y, 0.0, 0.1);
}

TEST(FindDoorway, IgnoresAWideGapOneTooNarrowForTheBodyAndOneBeyondTheLookAhead) {
  DoorPassConfig c;
  EXPECT_FALSE(find_doorway(wall_with_gap(1.2), slanted_route(), 5, c).has_value());
  EXPECT_FALSE(find_doorway(wall_with_gap(0.4), slanted_route(), 5, c).has_value());
  c.look_ahead_m = 1.0;  // the gap is 1.6 m along the route from its point 5
  EXPECT_FALSE(find_doorway(wall_with_gap(0.7), slanted_route(), 5, c).has_value());
}

TEST(FindDoorway, AGapTheSonarsHaveNotSeenThroughIsAHoleInTheDrawnWallNotADoor) {
  EXPECT_FALSE(find_doorway(wall_with_gap(0.7, false), slanted_route(), 5, DoorPassConfig{}));
}

TEST(FindDoorway, AGapBetweenTwoBoxesIsNoDoorway) {
  // Two boxes' outlines (the sonar draws surfaces), 0.7 m apart across the route at x = 2.05,
  // one turned 30 degrees: the faces either side of the gap do not lie on one line.
  SonarMap map;
  auto mark = [&](double x, double y) {
    int ix = 0, iy = 0;
    if (map.cell_of(x, y, ix, iy)) map.set_log_odds(ix, iy, 3.0f);
  };
  auto outline = [&](double cx, double cy, double sx, double sy, double yaw) {
    for (double t = -0.5; t <= 0.5; t += 0.02) {
      const double pts[4][2] = {
          {t * sx, -sy / 2}, {t * sx, sy / 2}, {-sx / 2, t * sy}, {sx / 2, t * sy}};
      for (const auto& p : pts)
        mark(cx + p[0] * std::cos(yaw) - p[1] * std::sin(yaw),
             cy + p[0] * std::sin(yaw) + p[1] * std::cos(yaw));
    }
  };
  outline(2.3, 0.3 + 0.35 + 0.4, 0.6, 0.8, 0.0);        // its near face at y = 0.65
  outline(2.3, 0.3 - 0.35 - 0.35, 0.5, 0.5, M_PI / 6);  // a corner towards the gap
  EXPECT_FALSE(find_doorway(map, slanted_route(), 5, DoorPassConfig{}).has_value());
  // Without the checks that the sides go on as one wall's line, it would be taken for one.
  DoorPassConfig loose;
  loose.wall_spread_m = 10;
  loose.seen_free_below = 10;  // unknown cells behind it counted as seen free
  loose.wall_share = 0;
  EXPECT_TRUE(find_doorway(map, slanted_route(), 5, loose).has_value());
}

// A unicycle driven by the pass's wheel speeds (0.4 m track, like the P3-AT's effective one) at
// 20 Hz, until the pass hands back or 40 s are up.
struct Drive {
  OdometrySnapshot pose;
  int64_t now_ns = kNow;
  std::vector<OdometrySnapshot> trail;
  std::vector<std::string> events;

  void run(DoorPass& pass, const SonarMap& map, const std::vector<RoutePoint>& route,
           const std::function<SonarSnapshot(const OdometrySnapshot&)>& scan) {
    for (int k = 0; k < 800; ++k) {
      const SonarSnapshot sonar = scan(pose);
      const auto c = pass.step(pose, map, route, nearest(route, pose), sonar,
                               axis_echo_points(sonar, 1.0), now_ns);
      if (!pass.event().empty()) events.push_back(pass.event());
      if (!c) return;
      const double dt = 0.05, v = (c->left_mps + c->right_mps) / 2;
      const double w = (c->right_mps - c->left_mps) / 0.4;
      pose.x_m += v * std::cos(pose.theta_rad) * dt;
      pose.y_m += v * std::sin(pose.theta_rad) * dt;
      pose.theta_rad += w * dt;
      now_ns += 50'000'000;
      trail.push_back(pose);
    }
  }
};

TEST(DoorPass, MeetsANarrowDoorAtASlantSquaresUpAndDrivesThroughOnItsAxis) {
  const SonarMap map = wall_with_gap(0.7);
  DoorPass pass;
  Drive drive;
  drive.pose = {kNow, 0.6, -0.2, 0.6};  // 1.4 m before the wall, 0.5 m off the gap, turned 34 deg
  drive.run(pass, map, slanted_route(),
            [](const OdometrySnapshot&) { return ring(kClear, kClear); });
  ASSERT_FALSE(drive.events.empty());
  EXPECT_NE(drive.events.front().find("door pass: a 0."), std::string::npos)
      << drive.events.front();
  EXPECT_EQ(drive.events.back(), "door pass: through the door");
  EXPECT_EQ(pass.stage(), DoorPass::Stage::Idle);
  // Through the gap's middle, square to the wall: within 4 cm of y = 0.3 and 0.1 rad of the
  // wall's normal wherever the body overlaps the wall.
  bool crossed = false;
  for (const OdometrySnapshot& p : drive.trail) {
    if (std::abs(p.x_m - 2.05) > 0.3) continue;
    crossed = true;
    EXPECT_NEAR(p.y_m, 0.3, 0.04) << "at x " << p.x_m;
    EXPECT_NEAR(p.theta_rad, 0.0, 0.1) << "at x " << p.x_m;
  }
  EXPECT_TRUE(crossed);
  EXPECT_GT(drive.pose.x_m, 2.4);
  // Past it, the same door does not begin again.
  const std::vector<RoutePoint> route = slanted_route();
  EXPECT_FALSE(pass.step(drive.pose, map, route, nearest(route, drive.pose), ring(kClear, kClear),
                         {}, drive.now_ns));
}

TEST(DoorPass, SomethingInTheDoorwayHandsBackAndTheDoorIsLeftAloneAWhile) {
  const SonarMap map = wall_with_gap(0.7);
  DoorPass pass;
  Drive drive;
  drive.pose = {kNow, 0.8, 0.3, 0.0};  // on the axis already, 1.2 m before the wall
  // A person standing in the doorway: sonar 3 and 4 see it within 0.35 m once the robot's
  // front is 0.3 m from the wall.
  drive.run(pass, map, slanted_route(), [](const OdometrySnapshot& p) {
    std::array<double, 8> front = kClear;
    const double gap = 2.0 - (p.x_m + 0.245);  // to the wall's face
    if (gap < 0.3) front[3] = front[4] = gap;
    return ring(front, kClear);
  });
  ASSERT_FALSE(drive.events.empty());
  EXPECT_EQ(drive.events.back(), "door pass: something is in the doorway: handing back");
  EXPECT_LT(drive.pose.x_m, 2.0 - 0.245 - 0.2);
  // Retried neither at once nor until retry_s are up.
  const SonarSnapshot clear = ring(kClear, kClear);
  const std::vector<RoutePoint> route = slanted_route();
  const size_t at = nearest(route, drive.pose);
  EXPECT_FALSE(pass.step(drive.pose, map, route, at, clear, {}, drive.now_ns + 1'000'000));
  const int64_t later = drive.now_ns + static_cast<int64_t>((pass.config().retry_s + 1) * 1e9);
  EXPECT_TRUE(pass.step(drive.pose, map, route, at, clear, {}, later));
}

TEST(DoorPass, AnAbortEndsAPassUnderWayAndLeavesTheDoorAlone) {
  const SonarMap map = wall_with_gap(0.7);
  const std::vector<RoutePoint> route = slanted_route();
  const SonarSnapshot clear = ring(kClear, kClear);
  DoorPass pass;
  pass.abort("the emergency stop fired", kNow);  // idle: nothing to end
  EXPECT_TRUE(pass.event().empty());
  const OdometrySnapshot before{kNow, 1.2, 0.1, 0.0};
  ASSERT_TRUE(pass.step(before, map, route, nearest(route, before), clear, {}, kNow));
  pass.abort("the emergency stop fired", kNow + 100'000'000);
  EXPECT_EQ(pass.stage(), DoorPass::Stage::Idle);
  EXPECT_EQ(pass.event(), "door pass: the emergency stop fired: handing back");
  EXPECT_FALSE(
      pass.step(before, map, route, nearest(route, before), clear, {}, kNow + 200'000'000));
}

TEST(DoorPass, AMiddleSonarSeeingTheWallMovesTheDoorAndTheRobotStepsAcross) {
  // The map has the gap 0.08 m right of where it is: the real one is centred on y = 0.38.
  const SonarMap map = wall_with_gap(0.7);
  DoorPass pass;
  Drive drive;
  drive.pose = {kNow, 1.3, 0.3, 0.0};  // on the map's axis, 0.7 m before the wall's face
  // Sonar 4 (10 degrees right) sees the real door's right frame while the robot is more than
  // 6 cm right of the real axis; sonar 3 sees through.
  drive.run(pass, map, slanted_route(), [](const OdometrySnapshot& p) {
    std::array<double, 8> front = kClear;
    if (p.y_m < 0.38 - 0.06 && p.x_m < 1.9) front[4] = 2.0 - (p.x_m + 0.245);
    return ring(front, kClear);
  });
  bool shifted = false;
  for (const std::string& e : drive.events)
    shifted = shifted ||
              e.find("sonar 4 sees the wall: the opening 0.08 m to the left") != std::string::npos;
  EXPECT_TRUE(shifted);
  ASSERT_FALSE(drive.events.empty());
  EXPECT_EQ(drive.events.back(), "door pass: through the door");
  // Through the real opening's middle, not the map's.
  for (const OdometrySnapshot& p : drive.trail) {
    if (std::abs(p.x_m - 2.05) > 0.3) continue;
    EXPECT_NEAR(p.y_m, 0.38, 0.05) << "at x " << p.x_m;
  }
}

TEST(DoorPass, DoesNotBeginFarOffTheAxisOrTooNearTheDoor) {
  const SonarMap map = wall_with_gap(0.7);
  const std::vector<RoutePoint> route = slanted_route();
  const SonarSnapshot clear = ring(kClear, kClear);
  DoorPass pass;
  const OdometrySnapshot far_aside{kNow, 1.0, -0.5, 0.0};  // 0.8 m off the axis
  EXPECT_FALSE(pass.step(far_aside, map, route, nearest(route, far_aside), clear, {}, kNow));
  const OdometrySnapshot too_near{kNow, 1.7, 0.3, 0.0};  // 0.35 m before the middle
  EXPECT_FALSE(pass.step(too_near, map, route, nearest(route, too_near), clear, {}, kNow));
  EXPECT_EQ(pass.stage(), DoorPass::Stage::Idle);
  const OdometrySnapshot before{kNow, 1.2, 0.1, 0.0};
  EXPECT_TRUE(pass.step(before, map, route, nearest(route, before), clear, {}, kNow));
  EXPECT_EQ(pass.stage(), DoorPass::Stage::Approach);
}

TEST(DoorPass, NeedsAPlannedRoute) {
  ControllerConfig config;
  config.goal = GoalConfig{};
  config.door_pass = DoorPassConfig{};
  EXPECT_THROW(ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmesh::fuzzy
