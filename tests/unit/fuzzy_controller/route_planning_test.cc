// SonarMap, plan_route and RouteGuide (goal mode's --plan-route): the sonar cone draws free space
// and an echo where it should, each reading once; routes go round walls through gaps wide enough
// for the robot and through a wall only as the last resort; the guide turns the rule base's goal
// bearing towards the route.
#include <gtest/gtest.h>

#include <cmath>

#include "services/fuzzy_controller/route_guide.h"
#include "services/fuzzy_controller/route_planner.h"
#include "services/fuzzy_controller/sonar_map.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

float at(const SonarMap& m, double x, double y) {
  int ix, iy;
  EXPECT_TRUE(m.cell_of(x, y, ix, iy));
  return m.log_odds(ix, iy);
}

// A wall of occupied cells along x = wall_x from y0 to y1.
void wall(SonarMap& m, double wall_x, double y0, double y1) {
  for (double y = y0; y <= y1; y += m.cell_m() / 2) {
    int ix, iy;
    ASSERT_TRUE(m.cell_of(wall_x, y, ix, iy));
    m.set_log_odds(ix, iy, 3);
  }
}

TEST(SonarMap, AReadingDrawsFreeSpaceUpToTheEchoAndTheEchoOnTheArcsMiddle) {
  SonarMap m;
  m.draw_reading(0, 0, 0, 15 * M_PI / 180, 1.5, true);
  EXPECT_TRUE(m.occupied(0, 0) == false);
  int ix, iy;
  ASSERT_TRUE(m.cell_of(1.5, 0, ix, iy));
  EXPECT_TRUE(m.occupied(ix, iy));
  EXPECT_LT(at(m, 0.8, 0), 0);                                      // free on the axis
  EXPECT_LT(at(m, 1.0 * std::cos(0.2), 1.0 * std::sin(0.2)), 0);    // free across the cone
  EXPECT_EQ(at(m, 1.5 * std::cos(0.22), 1.5 * std::sin(0.22)), 0);  // the arc's edge: unknown
  EXPECT_EQ(at(m, 2.0, 0), 0);                                      // behind the echo: unknown
  EXPECT_EQ(at(m, 1.0 * std::cos(0.5), 1.0 * std::sin(0.5)), 0);    // outside the cone
}

TEST(SonarMap, FarEchoesAreNotMarkedAndFreeSpaceStopsAtItsRange) {
  SonarMap m;
  m.draw_reading(0, 0, 0, 0.26, 4.0, true);
  EXPECT_EQ(at(m, 4.0, 0), 0);
  EXPECT_LT(at(m, 2.3, 0), 0);
  EXPECT_EQ(at(m, 3.0, 0), 0);
}

TEST(SonarMap, EachReadingIsDrawnOnceAndOnlyWhileFresh) {
  SonarMap m;
  SonarSnapshot s = testing::ring({5, 5, 5, 1.0, 5, 5, 5, 5}, {5, 5, 5, 5, 5, 5, 5, 5});
  for (auto& r : s.readings)
    r.age_s = 0.5;             // all old ...
  s.readings[3].age_s = 0.05;  // ... but sonar 3's
  const OdometrySnapshot pose{testing::kNow, 0, 0, 0};
  EXPECT_EQ(m.integrate(s, pose), 1);
  s.stamp_ns += 100'000'000;  // the next scan repeats the reading, 0.1 s older
  s.readings[3].age_s = 0.15;
  EXPECT_EQ(m.integrate(s, pose), 0);
  // Sonar 3 is at (0.245, 0.027) heading 10 degrees: its echo at 1 m.
  const double a = 10 * M_PI / 180;
  int ix, iy;
  ASSERT_TRUE(m.cell_of(0.245 + std::cos(a), 0.027 + std::sin(a), ix, iy));
  EXPECT_TRUE(m.occupied(ix, iy));
}

// The benchmark's doorways_29: a cone aimed into a 0.9 m doorway from 2 m is wider than the
// doorway and echoes off a door frame the map already holds; on the axis, that echo painted the
// doorway shut.
TEST(SonarMap, AnEchoOffADoorFrameTheMapHoldsLeavesTheDoorwayOpen) {
  const double frame_range = std::hypot(2.0, 0.45);  // the frame's corner, 13 degrees off axis
  for (const bool explain : {true, false}) {
    SCOPED_TRACE(explain ? "explained" : "on the axis");
    SonarMapConfig config;
    config.explain_echoes = explain;
    SonarMap m(config);
    wall(m, 2, -6, -0.45);  // a doorway from y = -0.45 to 0.45
    wall(m, 2, 0.45, 6);
    m.draw_reading(0, 0, 0, 15 * M_PI / 180, frame_range, true);
    int door_x, door_y;
    ASSERT_TRUE(m.cell_of(frame_range, 0, door_x, door_y));
    EXPECT_EQ(m.occupied(door_x, door_y), !explain);
    // Explained, one of the frames (the one nearer the axis; here they tie) gains the echo.
    const float frames = at(m, 2, 0.45) + at(m, 2, -0.45);
    EXPECT_FLOAT_EQ(frames, explain ? 6.9f : 6.0f);
  }
}

TEST(SonarMap, AnEchoNothingDrawnExplainsGoesOnTheAxis) {
  SonarMap m;
  wall(m, 2, 0.8, 6);  // a wall beyond the cone's edge at that range: it explains nothing
  m.draw_reading(0, 0, 0, 15 * M_PI / 180, 1.5, true);
  EXPECT_GT(at(m, 1.5, 0), 0.5f);
  EXPECT_EQ(at(m, 2, 0.8), 3.0f);
}

TEST(PlanRoute, AnEmptyMapGivesTheStraightWay) {
  const SonarMap m;
  const Route r = plan_route(m, {0, 0}, {4, 0});
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length_m, 4.0, 0.2);
}

TEST(PlanRoute, RoundAWallThroughAGapWideEnoughAndNotThroughOneTooNarrow) {
  SonarMap m;
  wall(m, 2, -6, 0.5);  // a gap of 1.0 m from y = 0.5 to 1.5
  wall(m, 2, 1.5, 6);
  const Route r = plan_route(m, {0, 0}, {4, 0});
  ASSERT_TRUE(r.found);
  bool through_gap = false;
  for (const RoutePoint& p : r.points)
    if (std::abs(p.x_m - 2) < 0.1) through_gap = p.y_m > 0.7 && p.y_m < 1.3;
  EXPECT_TRUE(through_gap);
  EXPECT_GT(r.length_m, 4.2);

  SonarMap narrow;
  wall(narrow, 2, -6, 0.5);  // a gap of 0.4 m: narrower than the robot
  wall(narrow, 2, 0.9, 6);
  EXPECT_FALSE(plan_route(narrow, {0, 0}, {4, 0}).found);
  RoutePlannerConfig last_resort;
  last_resort.wall_cost = 20;
  EXPECT_TRUE(plan_route(narrow, {0, 0}, {4, 0}, last_resort).found);
}

TEST(PlanRoute, TheRobotBesideAWallCanStillLeave) {
  SonarMap m;
  wall(m, 0.25, -6, 6);  // 0.25 m ahead: nearer than the clearance
  wall(m, -0.25, -6, 6);
  // Boxed between two walls 0.5 m apart with the goal along them: the escape radius lets the
  // start be left, but the way along is too narrow.
  EXPECT_FALSE(plan_route(m, {0, 0}, {0, 4}).found);
  SonarMap open_side;
  wall(open_side, 0.25, -6, 6);
  EXPECT_TRUE(plan_route(open_side, {0, 0}, {-3, 0}).found);
}

TEST(RouteGuide, TheBearingLeadsRoundAWallToItsGap) {
  RouteGuide guide;
  const OdometrySnapshot pose{testing::kNow, 0, 0, 0};
  const SonarSnapshot none;  // no readings: the map stays as drawn
  const RouteStep open = guide.step(none, pose, {4, 0}, testing::kNow);
  EXPECT_TRUE(open.on_route);
  EXPECT_NEAR(open.bearing_rad, 0, 0.15);

  RouteGuide walled;
  wall(walled.map(), 1.5, -6, 1.0);  // a gap above y = 1.0
  wall(walled.map(), 1.5, 2.2, 6);
  const RouteStep round = walled.step(none, pose, {4, 0}, testing::kNow);
  EXPECT_TRUE(round.on_route);
  EXPECT_FALSE(round.through_wall);
  EXPECT_GT(round.bearing_rad, 0.3);  // to the left, towards the gap
}

TEST(RouteGuide, AShutMapIsCrossedAtItsThinnestWallAndSaidOnce) {
  RouteGuide guide;
  wall(guide.map(), 1.5, -30, 29.9);  // no way round within the window
  const OdometrySnapshot pose{testing::kNow, 0, 0, 0};
  const SonarSnapshot none;
  const RouteStep first = guide.step(none, pose, {4, 0}, testing::kNow);
  EXPECT_TRUE(first.on_route);
  EXPECT_TRUE(first.through_wall);
  EXPECT_NE(first.event.find("thinnest wall"), std::string::npos) << first.event;
  const RouteStep again = guide.step(none, pose, {4, 0}, testing::kNow + 1'000'000'000);
  EXPECT_TRUE(again.event.empty()) << again.event;
}

}  // namespace
}  // namespace pmesh::fuzzy
