// CrossingGuard and the core's --crossing-guard: a robot that meets an echo in its path stands
// and looks; a wall is handed back to the rest of the controller, a person crossing is waited
// for, out of their lane, and crossed behind when there is time. The scenes are the small world
// of corridor_scene.h: a corridor, a walker going to and fro across it at 0.5 m/s, the eight
// front sonars cast as seven rays each, and a robot that drives what the guard commands (or
// straight on at 0.35 m/s when the guard does not act) with the P3-AT's 0.3 m/s^2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "corridor_scene.h"
#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/crossing_guard.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::Corridor;
using testing::Disc;
using testing::kNow;
using testing::Robot;
using testing::Sonars;
using testing::touches;

struct Drive {
  bool touched_walker = false;
  bool crossed = false;  // the whole body past the lane
  double crossed_at_s = -1;
  Robot robot;
};

// Drives the robot for `seconds`: the guard's command, or straight on at 0.35 m/s.
Drive drive(const Corridor& world, double seconds, CrossingGuard& guard) {
  Drive run;
  Sonars sonars;
  const double dt = 0.1, track = 0.4;
  for (double t = 0; t < seconds; t += dt) {
    const SonarSnapshot scan = sonars.sense(world, run.robot, t);
    OdometrySnapshot pose{scan.stamp_ns, run.robot.x, run.robot.y, run.robot.theta};
    const auto cmd = guard.step(scan, pose, 0.0, true, scan.stamp_ns);
    const double left = cmd ? cmd->left_mps : 0.35, right = cmd ? cmd->right_mps : 0.35;
    const double want = (left + right) / 2;
    run.robot.v += std::clamp(want - run.robot.v, -0.3 * dt, 0.3 * dt);
    run.robot.theta += (right - left) / track * dt;
    run.robot.x += run.robot.v * std::cos(run.robot.theta) * dt;
    run.robot.y += run.robot.v * std::sin(run.robot.theta) * dt;
    if (world.lane_x_m && touches(run.robot, world.walker(t))) run.touched_walker = true;
    if (world.lane_x_m && !run.crossed && run.robot.x - 0.3 > *world.lane_x_m + 0.25) {
      run.crossed = true;
      run.crossed_at_s = t;
    }
  }
  return run;
}

TEST(CrossingGuard, AWallInThePathIsLookedAtAndHandedBack) {
  Corridor world;
  world.posts.push_back({1.6, 0, 0.3});  // a post on the way
  CrossingGuard guard;
  Robot robot;
  Sonars sonars;
  bool looked = false, handed_back = false;
  const double dt = 0.1;
  double t = 0;
  for (; t < 6; t += dt) {
    const SonarSnapshot scan = sonars.sense(world, robot, t);
    const auto cmd = guard.step(scan, {scan.stamp_ns, robot.x, 0, 0}, 0.0, true, scan.stamp_ns);
    if (cmd) {
      looked = true;
      EXPECT_EQ(cmd->left_mps, 0) << cmd->reason;
      EXPECT_NE(cmd->reason.find("whether it moves"), std::string::npos) << cmd->reason;
    } else if (looked) {
      handed_back = true;
      break;
    }
    robot.v += std::clamp((cmd ? 0.0 : 0.35) - robot.v, -0.03, 0.03);
    robot.x += robot.v * dt;
  }
  EXPECT_TRUE(looked);
  EXPECT_TRUE(handed_back);
  EXPECT_EQ(guard.phase(), CrossingGuard::Phase::Idle);
  EXPECT_NE(guard.event().find("nothing in front moved"), std::string::npos) << guard.event();
  // Quiet until the robot has moved on: standing before the same post, no second look.
  const SonarSnapshot scan = sonars.sense(world, robot, t + 1);
  EXPECT_FALSE(guard.step(scan, {scan.stamp_ns, robot.x, 0, 0}, 0.0, true, scan.stamp_ns));
}

TEST(CrossingGuard, WithARouteOnlyAnEchoOnItIsLookedAt) {
  // The core names the transducers whose echo lies on the planned route; a post the route goes
  // round is beside it, and is left to the rest of the controller.
  Corridor world;
  world.posts.push_back({1.6, 0, 0.3});
  for (const bool on_route : {false, true}) {
    CrossingGuard guard;
    Sonars sonars;
    Robot robot;
    bool looked = false;
    for (double t = 0; t < 3; t += 0.1) {
      const SonarSnapshot scan = sonars.sense(world, robot, t);
      const std::vector<int> named = on_route ? std::vector<int>{2, 3, 4, 5} : std::vector<int>{};
      const auto cmd =
          guard.step(scan, {scan.stamp_ns, robot.x, 0, 0}, 0.0, true, scan.stamp_ns, named);
      looked = looked || cmd.has_value();
      if (!cmd) robot.x += 0.035;
    }
    EXPECT_EQ(looked, on_route);
  }
}

TEST(CrossingGuard, AStandingRobotLooksAtNothing) {
  Corridor world;
  world.posts.push_back({0.9, 0, 0.3});
  CrossingGuard guard;
  Sonars sonars;
  for (double t = 0; t < 2; t += 0.1) {
    const SonarSnapshot scan = sonars.sense(world, Robot{}, t);
    EXPECT_FALSE(guard.step(scan, {scan.stamp_ns, 0, 0, 0}, 0.0, true, scan.stamp_ns));
  }
}

TEST(CrossingGuard, AWalkerAcrossAWideCorridorIsWaitedForAndCrossedBehind) {
  // 3 m wide: the walker goes 1.14 m each side of the middle.
  Corridor world;
  world.lane_x_m = 2.2;
  for (const double phase : {0.0, 0.8, 1.6, 2.4, 3.2}) {
    world.walker_phase_m = phase;
    CrossingGuard guard;
    const Drive run = drive(world, 90, guard);
    EXPECT_FALSE(run.touched_walker) << "phase " << phase;
    EXPECT_TRUE(run.crossed) << "phase " << phase << ": stopped at x " << run.robot.x;
  }
}

TEST(CrossingGuard, AWalkerAcrossANarrowCorridorIsWaitedForWithoutEnd) {
  // 1.8 m wide: the walker sweeps the whole width, and no crossing fits in its absence.
  Corridor world;
  world.half_m = 0.9;
  world.reach_m = 0.55;
  world.lane_x_m = 2.2;
  for (const double phase : {0.0, 0.5, 1.0}) {
    world.walker_phase_m = phase;
    CrossingGuard guard;
    const Drive run = drive(world, 60, guard);
    EXPECT_FALSE(run.touched_walker) << "phase " << phase;
    EXPECT_FALSE(run.crossed) << "phase " << phase;
    EXPECT_LT(run.robot.x, *world.lane_x_m - 0.25 - 0.26) << "phase " << phase;
  }
}

TEST(CrossingGuard, APersonComingDownTheWayIsLeftToTheRestOfTheController) {
  // Standing in an oncoming walker's path is the worst answer: the guard hands the wheels back
  // as soon as the mover comes nearer than where it was first seen.
  Corridor world;
  world.oncoming_from_x_m = 3.5;
  CrossingGuard guard;
  Sonars sonars;
  Robot robot;
  bool acted = false;
  double handed_back_gap = -1;
  for (double t = 0; t < 8; t += 0.1) {
    const SonarSnapshot scan = sonars.sense(world, robot, t);
    const auto cmd = guard.step(scan, {scan.stamp_ns, robot.x, 0, 0}, 0.0, true, scan.stamp_ns);
    if (cmd) acted = true;
    if (acted && !cmd) {
      handed_back_gap = world.oncoming(t)->x - 0.25 - (robot.x + 0.254);
      break;
    }
    robot.v += std::clamp((cmd ? cmd->left_mps : 0.35) - robot.v, -0.03, 0.03);
    robot.x += robot.v * 0.1;
  }
  ASSERT_TRUE(acted);
  EXPECT_GT(handed_back_gap, 0.15) << guard.event();  // 1.1 s after the look began
  EXPECT_NE(guard.event().find("comes this way"), std::string::npos) << guard.event();
}

TEST(CrossingGuard, ASlowTrolleyGoingTheRobotsWayIsNotWaitedFor) {
  // Pushed along the corridor at 0.2 m/s ahead of the robot: 6 cm between two readings of a
  // transducer is no motion to the watch, and the trolley is left to the rest of the controller
  // like any obstacle.
  Corridor world;
  world.oncoming_from_x_m = 1.6;
  world.oncoming_mps = 0.2;
  CrossingGuard guard;
  Sonars sonars;
  Robot robot;
  bool acted = false, handed_back = false;
  for (double t = 0; t < 20 && !handed_back; t += 0.1) {
    const SonarSnapshot scan = sonars.sense(world, robot, t);
    const auto cmd = guard.step(scan, {scan.stamp_ns, robot.x, 0, 0}, 0.0, true, scan.stamp_ns);
    acted = acted || cmd.has_value();
    handed_back = acted && !cmd;
    robot.v += std::clamp((cmd ? cmd->left_mps : 0.35) - robot.v, -0.03, 0.03);
    robot.x += robot.v * 0.1;
  }
  ASSERT_TRUE(acted);
  EXPECT_TRUE(handed_back);
  EXPECT_EQ(guard.phase(), CrossingGuard::Phase::Idle);
  EXPECT_NE(guard.event().find("nothing in front moved"), std::string::npos) << guard.event();
}

TEST(CrossingGuard, WithoutTheGuardTheSameWalkerIsHit) {
  // The scene is a fair test: driving straight on at 0.35 m/s meets the walker.
  Corridor world;
  world.lane_x_m = 2.2;
  int hit = 0;
  for (const double phase : {0.0, 0.8, 1.6, 2.4, 3.2}) {
    world.walker_phase_m = phase;
    Robot robot;
    for (double t = 0; t < 20; t += 0.1) {
      robot.x += 0.35 * 0.1;
      if (touches(robot, world.walker(t))) {
        ++hit;
        break;
      }
    }
  }
  EXPECT_GE(hit, 2);
}

TEST(CrossingGuardInCore, TakesTheWheelsBeforeTheRouteAndNeedsGoalMode) {
  ControllerConfig config;
  config.goal = GoalConfig{5, 0};
  config.crossing = CrossingGuardConfig{};
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config);
  Corridor world;
  world.posts.push_back({1.5, 0, 0.3});
  // Driving at 0.35 m/s towards the post: the guard stops the robot to look.
  bool looked = false;
  Decision d;
  Sonars sonars;
  // (The first scans lack transducers that have not fired yet; the core stops for them.)
  for (int i = 0; i < 8; ++i) {
    const double t = 0.1 * i, x = 0.35 * t;
    Robot robot;
    robot.x = x;
    const SonarSnapshot scan = sonars.sense(world, robot, t);
    core.on_odometry({scan.stamp_ns, x, 0, 0});
    d = core.step(scan, std::nullopt, scan.stamp_ns);
    looked = looked || d.goal_event.find("looking whether it moves") != std::string::npos;
  }
  EXPECT_EQ(d.left_mps, 0);
  EXPECT_EQ(d.right_mps, 0);
  EXPECT_NE(d.reason.find("crossing guard"), std::string::npos) << d.reason;
  EXPECT_TRUE(looked);

  ControllerConfig no_goal;
  no_goal.crossing = CrossingGuardConfig{};
  EXPECT_THROW(ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), no_goal),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmesh::fuzzy
