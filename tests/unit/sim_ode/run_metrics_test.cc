// The avoidance benchmark's metrics on hand-made trajectories, where every figure is known.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_ode/run_metrics.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

// A 10 x 4 m room split at x = 5 by a wall with a 1 m door at y = 2; the goal at (8, 2).
WorldSpec room_with_door() {
  return parse_world(R"(
start: {x: 1, y: 2}
goal: {x: 8, y: 2}
walls:
  - {from: [0, 0], to: [10, 0]}
  - {from: [0, 4], to: [10, 4]}
  - {from: [0, 0], to: [0, 4]}
  - {from: [10, 0], to: [10, 4]}
  - {from: [5, 0], to: [5, 1.5]}
  - {from: [5, 2.5], to: [5, 4]}
doors:
  - {from: [5, 1.5], to: [5, 2.5]}
)",
                     "door.yaml");
}

TrajectorySample at(double t, double x, double y, double clearance = 1.5, uint32_t st = 0,
                    uint32_t mv = 0) {
  TrajectorySample s;
  s.time_s = t;
  s.truth = {x, y, 0};
  s.odometry = s.truth;
  s.extras = {0, clearance, st, mv};
  return s;
}

// Straight along y = 2 from x = 1 at `v` m/s for `seconds`, sampled every 0.1 s.
std::vector<TrajectorySample> straight(double v, double seconds) {
  std::vector<TrajectorySample> out;
  for (int i = 0; i <= static_cast<int>(std::lround(seconds * 10)); ++i)
    out.push_back(at(i * 0.1, 1 + v * i * 0.1, 2));
  return out;
}

TEST(RunMetrics, SteadyDriveThroughTheDoorToTheGoal) {
  const RunMetrics m = compute_run_metrics(room_with_door(), straight(0.35, 20));
  EXPECT_NEAR(m.duration_s, 20, 1e-9);
  EXPECT_NEAR(m.distance_m, 7.0, 1e-6);
  EXPECT_NEAR(m.mean_speed_mps, 0.35, 1e-6);
  EXPECT_NEAR(m.p95_speed_mps, 0.35, 1e-6);
  EXPECT_NEAR(m.clear_mean_speed_mps, 0.35, 1e-6);
  EXPECT_EQ(m.doors, 1);
  EXPECT_EQ(m.doors_passed, 1);
  EXPECT_EQ(m.door_crossings, 1);
  EXPECT_EQ(m.wide_doors, 1);
  EXPECT_EQ(m.wide_doors_passed, 1);
  EXPECT_TRUE(m.goal_reached);
  // Within 0.3 m of (8, 2): x >= 7.7, i.e. 6.7 m from the start at 0.35 m/s.
  EXPECT_NEAR(m.time_to_goal_s, 19.2, 0.11);
  EXPECT_NEAR(m.stuck_s, 0, 1e-9);
  EXPECT_EQ(m.static_collisions, 0u);
}

TEST(RunMetrics, StandingStillIsStuckAndReachesNothing) {
  std::vector<TrajectorySample> s;
  for (int i = 0; i <= 300; ++i)
    s.push_back(at(i * 0.1, 1, 2));
  const RunMetrics m = compute_run_metrics(room_with_door(), s);
  EXPECT_NEAR(m.stuck_s, 30, 1e-6);
  EXPECT_NEAR(m.stuck_share, 1, 1e-6);
  EXPECT_FALSE(m.goal_reached);
  EXPECT_DOUBLE_EQ(m.time_to_goal_s, -1);
  EXPECT_NEAR(m.final_goal_distance_m, 7, 1e-9);
  EXPECT_EQ(m.doors_passed, 0);
  EXPECT_GT(m.visited_share, 0);
  EXPECT_LT(m.visited_share, 0.1);
}

TEST(RunMetrics, StuckOnlyWhileItMakesNoProgress) {
  // 10 s driving at 0.35 m/s, then 20 s wiggling within 5 cm, then 10 s driving again.
  std::vector<TrajectorySample> s;
  double t = 0, x = 1;
  for (int i = 0; i < 100; ++i, t += 0.1, x += 0.035)
    s.push_back(at(t, x, 2));
  const double hold = x;
  for (int i = 0; i < 200; ++i, t += 0.1)
    s.push_back(at(t, hold + 0.05 * std::sin(i * 0.3), 2));
  for (int i = 0; i <= 100; ++i, t += 0.1, x += 0.035)
    s.push_back(at(t, hold + (x - hold), 2));
  const RunMetrics m = compute_run_metrics(room_with_door(), s);
  // Windows that start in the wiggle and end before the drive has taken the robot 0.2 m on are
  // stuck: from about 9.5 s (0.175 m of driving left) to about 34 s (5.7 s into the drive).
  EXPECT_GT(m.stuck_s, 19);
  EXPECT_LT(m.stuck_s, 26);
  EXPECT_LT(m.stuck_share, 0.65);
}

TEST(RunMetrics, CollisionsClearanceAndClearSpeedComeFromTheSamples) {
  std::vector<TrajectorySample> s = straight(0.3, 10);
  // The second half near an obstacle, slower: clearance 0.2 m, then a static and a moving hit.
  for (size_t i = 50; i < s.size(); ++i) {
    s[i].truth.x = s[50].truth.x + 0.1 * (s[i].time_s - 5);
    s[i].extras.clearance = 0.2;
  }
  s.back().extras.static_collisions = 1;
  s.back().extras.moving_collisions = 2;
  s.back().extras.clearance = 0;
  const RunMetrics m = compute_run_metrics(room_with_door(), s);
  EXPECT_EQ(m.static_collisions, 1u);
  EXPECT_EQ(m.moving_collisions, 2u);
  EXPECT_DOUBLE_EQ(m.min_clearance_m, 0);
  EXPECT_NEAR(m.clear_mean_speed_mps, 0.3, 1e-6);
  EXPECT_NEAR(m.clear_time_s, 5, 1e-6);
  EXPECT_NEAR(m.mean_speed_mps, (1.5 + 0.5) / 10, 1e-6);
  EXPECT_NEAR(m.p95_speed_mps, 0.3, 1e-6);
}

TEST(RunMetrics, CrossingADoorTwiceCountsOneDoorPassed) {
  std::vector<TrajectorySample> s;
  for (int i = 0; i <= 40; ++i)
    s.push_back(at(i * 0.5, 4 + 0.1 * i, 2));  // to x = 8 through the door
  for (int i = 1; i <= 40; ++i)
    s.push_back(at(20 + i * 0.5, 8 - 0.1 * i, 2));  // and back
  const RunMetrics m = compute_run_metrics(room_with_door(), s);
  EXPECT_EQ(m.doors_passed, 1);
  EXPECT_EQ(m.door_crossings, 2);
  // A path beside the door (through the wall line at y = 1, which only a collision allows) is no
  // door passed.
  std::vector<TrajectorySample> beside{at(0, 4, 1), at(1, 6, 1)};
  EXPECT_EQ(compute_run_metrics(room_with_door(), beside).doors_passed, 0);
}

TEST(RunMetrics, JsonNamesEveryField) {
  const std::string json = metrics_json(compute_run_metrics(room_with_door(), straight(0.35, 20)));
  for (const char* key : {"static_collisions", "moving_collisions", "min_clearance_m",
                          "mean_speed_mps", "p95_speed_mps", "stuck_s", "visited_share",
                          "doors_passed", "goal_reached", "time_to_goal_s"})
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key;
  EXPECT_NE(json.find("\"goal_reached\": true"), std::string::npos);
}

}  // namespace
}  // namespace pmesh::sim
