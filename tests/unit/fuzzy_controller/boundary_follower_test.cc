// BoundaryFollower (goal mode's way out of dead ends): the ranges it reads off the ring, when it
// starts following and on which side, the virtual bearing that keeps the wall at its distance,
// DistBug's leave rule, giving a boundary up, and the core handing the rule base its bearing.
#include "services/fuzzy_controller/boundary_follower.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "services/fuzzy_controller/controller_core.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::kNow;

constexpr double kDeg = M_PI / 180;
constexpr int64_t kSecond = 1'000'000'000;

// The Pioneer 3-AT's 16 sonar headings (front ring 0-7, rear ring 8-15), degrees.
constexpr std::array<double, 16> kHeadingsDeg = {90,  50,   30,   10,   -10, -30, -50, -90,
                                                 -90, -130, -150, -170, 170, 150, 130, 90};

// A whole ring where each sonar reads the nearest of: a wall along the left or right side at
// the given distance (0: none), a wall straight ahead (0: none); 5 m (no echo) otherwise.
SonarSnapshot ring(double left_wall, double right_wall, double ahead_wall = 0) {
  SonarSnapshot s;
  s.stamp_ns = kNow;
  s.max_range_m = 5.0;
  for (int i = 0; i < 16; ++i) {
    const double h = kHeadingsDeg[i] * kDeg;
    double r = 5.0;
    if (left_wall > 0 && std::sin(h) > 0.1) r = std::min(r, left_wall / std::sin(h));
    if (right_wall > 0 && std::sin(h) < -0.1) r = std::min(r, right_wall / -std::sin(h));
    if (ahead_wall > 0 && std::cos(h) > 0.1) r = std::min(r, ahead_wall / std::cos(h));
    SonarRange reading;
    reading.index = i;
    reading.echo = r < 5.0;
    reading.range_m = r;
    reading.age_s = 0.05;
    reading.heading_rad = h;
    s.readings.push_back(reading);
  }
  return s;
}

constexpr double kAge = 0.5;  // the readings' freshness limit in these tests

TEST(BoundaryFollowerRanges, TowardsADirectionAndUnknownIsNotFree) {
  const SonarSnapshot s = ring(0, 0, 2.0);
  EXPECT_NEAR(BoundaryFollower::range_towards(s, 0, 0.2, kAge), 2.0 / std::cos(10 * kDeg), 1e-9);
  EXPECT_DOUBLE_EQ(BoundaryFollower::range_towards(s, M_PI / 2, 0.2, kAge), 5.0);  // no echo
  SonarSnapshot stale = s;
  for (SonarRange& r : stale.readings)
    r.age_s = 2.0;
  EXPECT_DOUBLE_EQ(BoundaryFollower::range_towards(stale, M_PI / 2, 0.2, kAge), 0.0);
}

TEST(BoundaryFollowerRanges, SideDistanceOfAWallAlongsideAndOfOneAhead) {
  EXPECT_NEAR(BoundaryFollower::side_distance(ring(0, 0.6), -1, kAge), 0.6, 1e-9);
  EXPECT_DOUBLE_EQ(BoundaryFollower::side_distance(ring(0, 0.6), +1, kAge), 5.0);
  // Facing a wall 0.6 m ahead, the 30 degree sonar projects it to 0.35 m on either side: a
  // follow that starts facing the wall turns away from it first.
  EXPECT_NEAR(BoundaryFollower::side_distance(ring(0, 0, 0.6), +1, kAge),
              0.6 / std::cos(30 * kDeg) * 0.5, 1e-9);
}

TEST(BoundaryFollower, OpenWayGoesForTheGoal) {
  BoundaryFollower f({});
  const BoundaryStep s = f.step(0.4, 5, 3.0, ring(0, 0), kAge, kNow);
  EXPECT_DOUBLE_EQ(s.bearing_rad, 0.4);
  EXPECT_EQ(s.wall_side, 0);
  EXPECT_TRUE(s.event.empty());
}

TEST(BoundaryFollower, AHitFollowsWithTheWallOnTheLessOpenSide) {
  // Blocked ahead, the goal ahead, the right side nearer: turn left, the wall on the right.
  BoundaryFollower f({});
  const BoundaryStep s = f.step(0.0, 5, 0.5, ring(0, 0.4, 0.5), kAge, kNow);
  EXPECT_EQ(s.wall_side, -1);
  EXPECT_NE(s.event.find("blocked"), std::string::npos);
  EXPECT_GT(s.bearing_rad, 0);  // the wall too near: away from it, to the left
  EXPECT_TRUE(f.following());
  EXPECT_EQ(f.follows(), 1);
}

TEST(BoundaryFollower, AHitWithTheSidesAlikeTurnsTowardsTheGoalsSide) {
  BoundaryFollower f({});
  EXPECT_EQ(f.step(-0.3, 5, 0.5, ring(0, 0, 0.5), kAge, kNow).wall_side, +1);  // turn right
  BoundaryFollower g({});
  EXPECT_EQ(g.step(+0.3, 5, 0.5, ring(0, 0, 0.5), kAge, kNow).wall_side, -1);  // turn left
}

TEST(BoundaryFollower, AGoalBehindIsNoHit) {
  BoundaryFollower f({});
  EXPECT_EQ(f.step(2.5, 5, 0.5, ring(0, 0, 0.5), kAge, kNow).wall_side, 0);
}

TEST(BoundaryFollower, StallOnlyIgnoresHits) {
  BoundaryFollowConfig c;
  c.on_hit = false;
  BoundaryFollower f(c);
  EXPECT_EQ(f.step(0.0, 5, 0.5, ring(0, 0.4, 0.5), kAge, kNow).wall_side, 0);
}

TEST(BoundaryFollower, VirtualBearingKeepsTheWallAtItsDistance) {
  BoundaryFollower f({});
  ASSERT_EQ(f.step(0.0, 5, 0.5, ring(0, 0.4, 0.5), kAge, kNow).wall_side, -1);
  const double k = BoundaryFollowConfig{}.wall_gain_rad_per_m;
  // Wall on the right at the wanted 0.6 m: straight on.
  EXPECT_NEAR(f.step(-1.5, 5, 3, ring(0, 0.6), kAge, kNow + kSecond).bearing_rad, 0, 1e-9);
  // 0.1 m too far: a little to the right, towards it.
  EXPECT_NEAR(f.step(-1.5, 5, 3, ring(0, 0.7), kAge, kNow + kSecond).bearing_rad, -0.1 * k, 1e-9);
  // Fallen away (a corner, a doorway): towards it, at most towards_wall_rad.
  EXPECT_NEAR(f.step(-1.5, 5, 3, ring(0, 0), kAge, kNow + kSecond).bearing_rad,
              -BoundaryFollowConfig{}.towards_wall_rad, 1e-9);
  // Too near: away, at most away_from_wall_rad.
  EXPECT_NEAR(f.step(-1.5, 5, 3, ring(0, 0.2), kAge, kNow + kSecond).bearing_rad,
              BoundaryFollowConfig{}.away_from_wall_rad, 1e-9);
}

TEST(BoundaryFollower, LeavesByDistBugsRuleOnlyAfterTheMinimumFollow) {
  BoundaryFollower f({});
  ASSERT_EQ(f.step(0.0, 5, 0.5, ring(0, 0.4, 0.5), kAge, kNow).wall_side, -1);
  // The goal to the right, through an opening the wall-side sonars see 3 m into: free 2 m
  // (trusted) - 0.7 m (blocked) = 1.3 m usable; 5 - 1.3 < 5 - 0.3. Too early at 1 s, then left.
  EXPECT_EQ(f.step(-M_PI / 2, 5, 3, ring(0, 3), kAge, kNow + kSecond).wall_side, -1);
  const BoundaryStep s = f.step(-M_PI / 2, 5, 3, ring(0, 3), kAge, kNow + 3 * kSecond);
  EXPECT_EQ(s.wall_side, 0);
  EXPECT_NE(s.event.find("boundary left"), std::string::npos);
  EXPECT_DOUBLE_EQ(s.bearing_rad, -M_PI / 2);  // the goal's own bearing again
}

TEST(BoundaryFollower, DoesNotLeaveWhileTheGoalIsBehindTheWall) {
  BoundaryFollower f({});
  ASSERT_EQ(f.step(0.0, 5, 0.5, ring(0, 0.4, 0.5), kAge, kNow).wall_side, -1);
  // Along the wall, the goal beyond it (to the right), no nearer than the hit point.
  EXPECT_EQ(f.step(-M_PI / 2, 5, 3, ring(0, 0.6), kAge, kNow + 5 * kSecond).wall_side, -1);
}

TEST(BoundaryFollower, GivesABoundaryUpAndTheNextStallTakesTheOtherSide) {
  BoundaryFollowConfig c;
  c.on_hit = false;
  BoundaryFollower f(c);
  int64_t t = kNow;
  EXPECT_EQ(f.step(-M_PI / 2, 5, 3, ring(0, 0.6), kAge, t).wall_side, 0);
  t += static_cast<int64_t>(c.stall_s * kSecond);
  const int first = f.step(-M_PI / 2, 5, 3, ring(0, 0.6), kAge, t).wall_side;
  ASSERT_NE(first, 0);
  t += static_cast<int64_t>(c.max_follow_s * kSecond);
  const BoundaryStep given_up = f.step(-M_PI / 2, 5, 3, ring(0, 0.6), kAge, t);
  EXPECT_EQ(given_up.wall_side, 0);
  EXPECT_NE(given_up.event.find("given up"), std::string::npos);
  t += static_cast<int64_t>(c.stall_s * kSecond);
  EXPECT_EQ(f.step(-M_PI / 2, 5, 3, ring(0, 0.6), kAge, t).wall_side, -first);
  EXPECT_EQ(f.follows(), 2);
}

TEST(BoundaryFollower, ProgressTowardsTheGoalIsNoStall) {
  BoundaryFollowConfig c;
  c.on_hit = false;
  BoundaryFollower f(c);
  double distance = 10;
  for (int64_t t = kNow; t < kNow + 60 * kSecond; t += kSecond, distance -= 0.1)
    EXPECT_EQ(f.step(0, distance, 3, ring(0, 0), kAge, t).wall_side, 0);
}

TEST(BoundaryFollowerInCore, TheRuleBaseGetsTheVirtualBearingAndTheServiceTheEvent) {
  ControllerConfig config;
  config.goal = GoalConfig{5, 0};  // straight ahead, behind the wall
  config.boundary = BoundaryFollowConfig{};
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config);
  core.on_odometry({kNow, 0, 0, 0});
  SonarSnapshot s = ring(0, 0.4, 0.5);
  const Decision d = core.step(s, std::nullopt, kNow);
  EXPECT_EQ(d.boundary_side, -1);
  EXPECT_NE(d.goal_event.find("following the boundary"), std::string::npos);
  EXPECT_GT(d.goal_bearing_input_rad, 0);  // away from the near wall on the right
  EXPECT_GT(d.right_mps - d.left_mps, 0);  // turning left
  EXPECT_NE(d.reason.find("following the boundary on the right"), std::string::npos);

  config.boundary.reset();  // the default: off
  ControllerCore plain(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config);
  plain.on_odometry({kNow, 0, 0, 0});
  const Decision p = plain.step(s, std::nullopt, kNow);
  EXPECT_EQ(p.boundary_side, 0);
  EXPECT_TRUE(p.goal_event.empty());
  EXPECT_DOUBLE_EQ(p.goal_bearing_input_rad, 0);
}

}  // namespace
}  // namespace pmesh::fuzzy
