// Moving obstacles: the path a mover follows, the loader's section, and the simulation: a mover
// walking into a standing robot is a collision (counted as moving, whoever hit whom), the sonar
// sees it, the truth's clearance follows it.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_ode/mover_path.h"
#include "sim_ode/simulation.h"
#include "sim_ode/trajectory_csv.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

TEST(MoverPath, WaitsThenGoesBackAndForth) {
  MoverSpec m;
  m.radius = 0.25;
  m.path = {{0, 0}, {2, 0}};
  m.speed = 0.5;
  m.start_delay_s = 1;
  const MoverPath p(m);
  EXPECT_DOUBLE_EQ(p.length(), 2);
  EXPECT_NEAR(p.at(0.5).x, 0, 1e-9);
  EXPECT_NEAR(p.at(0.5).vx, 0, 1e-9);
  EXPECT_NEAR(p.at(3).x, 1, 1e-9);
  EXPECT_NEAR(p.at(3).vx, 0.5, 1e-9);
  EXPECT_NEAR(p.at(7).x, 1, 1e-9);  // on the way back
  EXPECT_NEAR(p.at(7).vx, -0.5, 1e-9);
  EXPECT_NEAR(p.at(9).x, 0, 1e-9);
}

TEST(MoverPath, LoopsRoundAClosedPath) {
  MoverSpec m;
  m.size_x = m.size_y = 0.5;
  m.path = {{0, 0}, {1, 0}, {1, 1}};
  m.speed = 1;
  m.loop = true;
  const MoverPath p(m);
  EXPECT_NEAR(p.length(), 2 + std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p.at(1.5).y, 0.5, 1e-9);
  EXPECT_NEAR(p.at(p.length() + 0.5).x, 0.5, 1e-9);
}

TEST(MoverLoader, ReadsMoversAndNamesErrors) {
  const WorldSpec w = parse_world(R"(
start: {x: 0, y: 0}
goal: {x: 4, y: 1}
movers:
  - {name: walker, radius: 0.25, speed: 0.5, path: [[2, -2], [2, 2]], start_delay: 3}
  - {size: [0.6, 0.5], loop: true, path: [[5, 0], [6, 0], [6, 1]]}
doors:
  - {from: [1, -1], to: [1, 1]}
)",
                                  "movers.yaml");
  ASSERT_EQ(w.movers.size(), 2u);
  EXPECT_EQ(w.movers[0].name, "walker");
  EXPECT_DOUBLE_EQ(w.movers[0].start_delay_s, 3);
  EXPECT_TRUE(w.movers[1].loop);
  EXPECT_EQ(w.movers[1].path.size(), 3u);
  ASSERT_TRUE(w.goal);
  EXPECT_DOUBLE_EQ(w.goal->y, 1);
  ASSERT_EQ(w.doors.size(), 1u);

  auto error_of = [](const std::string& yaml) {
    try {
      parse_world(yaml, "bad.yaml");
    } catch (const WorldFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("movers:\n  - {radius: 0.2, path: [[0, 0]]}\n").find("movers[0].path"),
            std::string::npos);
  EXPECT_NE(error_of("movers:\n  - {path: [[3, 0], [4, 0]]}\n").find("either"), std::string::npos);
  EXPECT_NE(
      error_of("movers:\n  - {radius: 0.2, path: [[3, 0], [4, x]]}\n").find("movers[0].path[1]"),
      std::string::npos);
  EXPECT_NE(error_of("movers:\n  - {radius: 0.2, speed: -1, path: [[3, 0], [4, 0]]}\n")
                .find("movers[0].speed"),
            std::string::npos);
}

// A person walking across the robot's position at 0.5 m/s while the robot stands still.
WorldSpec crossing() {
  return parse_world(R"(
start: {x: 0, y: 0}
movers:
  - {name: person, radius: 0.25, speed: 0.5, path: [[0, 2], [0, -2]]}
)",
                     "crossing.yaml");
}

TEST(MovingObstacle, WalkingIntoAStandingRobotIsAMovingCollision) {
  Simulation sim(crossing());
  EXPECT_GT(sim.truth().clearance(), 1.0);
  sim.run_for(4.5);
  EXPECT_GE(sim.truth().moving_collision_count(), 1u);
  EXPECT_EQ(sim.truth().collision_count(), sim.truth().moving_collision_count());
  ASSERT_FALSE(sim.truth().collisions().empty());
  EXPECT_EQ(sim.truth().collisions().front().obstacle, "person");
  EXPECT_TRUE(sim.truth().collisions().front().moving);
  // The kinematic body is not stopped by the robot: it pushed it aside (a parked robot too).
  const Pose2D moved = sim.truth_state().pose;
  EXPECT_GT(std::hypot(moved.x, moved.y), 0.05);
  const auto& last = sim.trajectory().samples().back();
  EXPECT_EQ(last.extras.moving_collisions, sim.truth().moving_collision_count());
}

TEST(MovingObstacle, TheSonarSeesItAndTheClearanceFollowsIt) {
  WorldSpec w = parse_world(R"(
start: {x: 0, y: 0}
movers:
  - {name: trolley, size: [0.5, 0.5], speed: 0.5, path: [[3, 0], [1.5, 0]]}
)",
                            "ahead.yaml");
  Simulation sim(w);
  sim.run_for(0.5);
  const double before = sim.truth().clearance();
  EXPECT_NEAR(before, 2.75 - 0.25 - 0.254, 0.02);  // it has come 0.25 m closer
  sim.run_for(2.5);                                // the trolley has come to 1.5 m
  EXPECT_NEAR(sim.truth().clearance(), 1.5 - 0.25 - 0.254, 0.02);
  const RobotTelemetry t = sim.take_telemetry();
  double nearest = 1e9;
  for (const auto& s : t.sonars_fired)
    if (s.index == 3 || s.index == 4) nearest = std::min(nearest, s.range_mm / 1000);
  EXPECT_LT(nearest, 1.4);
}

TEST(TrajectoryRecorder, TheFinalSampleIsKeptWhateverThePeriod) {
  // A run that ends at its goal between two samples must still have the instant it reached it
  // (regression: a goal run ended by the simulator within 0.3 m had its last sample at 0.301 m).
  Simulation sim(crossing());
  sim.run_for(1.02);
  const double last = sim.trajectory().samples().back().time_s;
  sim.record_final_sample();
  EXPECT_GT(sim.trajectory().samples().back().time_s, last);
  EXPECT_NEAR(sim.trajectory().samples().back().time_s, sim.sim_seconds(), 1e-9);
  const size_t n = sim.trajectory().samples().size();
  sim.record_final_sample();  // the same instant twice is one sample
  EXPECT_EQ(sim.trajectory().samples().size(), n);
}

TEST(TrajectoryCsv, RoundTrips) {
  Simulation sim(crossing());
  sim.run_for(4.5);
  const std::string path = testing::TempDir() + "/traj.csv";
  write_trajectory_csv(path, sim.trajectory().samples());
  const auto back = read_trajectory_csv(path);
  ASSERT_EQ(back.size(), sim.trajectory().samples().size());
  EXPECT_NEAR(back.back().truth.x, sim.trajectory().samples().back().truth.x, 1e-3);
  EXPECT_EQ(back.back().extras.moving_collisions,
            sim.trajectory().samples().back().extras.moving_collisions);
}

}  // namespace
}  // namespace pmesh::sim
