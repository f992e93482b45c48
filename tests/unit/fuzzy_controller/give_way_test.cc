// GiveWay and the core's --give-way: a person coming down the corridor towards the robot is told
// from a wall or a post by how its echo comes nearer, and the robot steps to the side with room
// and stands until they have passed. The scenes are corridor_scene.h's, with a robot that drives
// what the guard commands, or else straight on at 0.35 m/s and stops for an echo within 0.25 m of
// a middle sonar (the emergency stop).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "corridor_scene.h"
#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/give_way.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::Corridor;
using testing::Disc;
using testing::Robot;
using testing::Sonars;
using testing::touches;

struct Drive {
  bool touched = false;  // the oncoming mover touched the body
  bool acted = false;
  double x_last_acted_m = 0;    // where the guard's last command was
  double min_gap_m = INFINITY;  // between the body and the mover, roughly (centres less radii)
  std::string events;
  Robot robot;
};

bool emergency(const SonarSnapshot& scan) {
  for (const SonarRange& r : scan.readings)
    if (r.index >= 2 && r.index <= 5 && r.echo && r.range_m < 0.25) return true;
  return false;
}

// `seconds` of driving from (0, start_y) facing +x; `turning`: the robot's own drive arcs left.
Drive drive(const Corridor& world, double seconds, GiveWay* guard, double turning_rad_s = 0,
            double start_y_m = 0) {
  Drive run;
  run.robot.y = start_y_m;
  Sonars sonars;
  const double dt = 0.1, track = 0.4;
  for (double t = 0; t < seconds; t += dt) {
    const SonarSnapshot scan = sonars.sense(world, run.robot, t);
    const OdometrySnapshot pose{scan.stamp_ns, run.robot.x, run.robot.y, run.robot.theta};
    const std::optional<DriveCommand> cmd = guard ? guard->step(scan, pose) : std::nullopt;
    if (guard && !guard->event().empty()) run.events += guard->event() + "\n";
    run.acted = run.acted || cmd.has_value();
    if (cmd) run.x_last_acted_m = run.robot.x;
    double left = 0.35 - turning_rad_s * track / 2, right = 0.35 + turning_rad_s * track / 2;
    if (cmd) {
      left = cmd->left_mps;
      right = cmd->right_mps;
    } else if (emergency(scan)) {
      left = right = 0;
    }
    const double want = (left + right) / 2;
    run.robot.v += std::clamp(want - run.robot.v, -0.3 * dt, 0.3 * dt);
    run.robot.theta += (right - left) / track * dt;
    run.robot.x += run.robot.v * std::cos(run.robot.theta) * dt;
    run.robot.y += run.robot.v * std::sin(run.robot.theta) * dt;
    if (const std::optional<Disc> mover = world.oncoming(t)) {
      run.touched = run.touched || touches(run.robot, *mover);
      run.min_gap_m = std::min(
          run.min_gap_m, std::hypot(mover->x - run.robot.x, mover->y - run.robot.y) - 0.25 - 0.36);
    }
  }
  return run;
}

// A corridor half_m each side of the middle, and a walker coming down it from from_x_m on the
// line y_m at 0.5 m/s.
Corridor walker_coming(double half_m, double from_x_m, double y_m) {
  Corridor world;
  world.half_m = half_m;
  world.oncoming_from_x_m = from_x_m;
  world.oncoming_y_m = y_m;
  return world;
}

TEST(GiveWay, APersonComingDownTheCorridorIsSteppedAsideForAndPasses) {
  // A 2 m corridor, the walker a little left of the middle: the robot steps right, stands, and
  // drives on once the walker has gone by.
  const Corridor world = walker_coming(1.0, 6.0, 0.2);
  GiveWay guard;
  const Drive run = drive(world, 25, &guard);
  EXPECT_FALSE(run.touched) << run.events;
  EXPECT_NE(run.events.find("comes this way"), std::string::npos) << run.events;
  EXPECT_NE(run.events.find("to the right"), std::string::npos) << run.events;
  EXPECT_NE(run.events.find("handed back"), std::string::npos) << run.events;
  EXPECT_EQ(guard.phase(), GiveWay::Phase::Idle);
  EXPECT_GT(run.robot.x, run.x_last_acted_m + 1.0);  // and then on along the corridor
  std::printf("give way: nearest %.2f m, end (%.2f, %.2f, %.2f), events:\n%s", run.min_gap_m,
              run.robot.x, run.robot.y, run.robot.theta, run.events.c_str());
}

TEST(GiveWay, WithoutItTheSameWalkerTouchesTheRobot) {
  // The scene is a fair test: driving on and stopping for the echo, the robot is walked into.
  const Corridor world = walker_coming(1.0, 6.0, 0.2);
  EXPECT_TRUE(drive(world, 25, nullptr).touched);
}

TEST(GiveWay, NearTheMiddleTheSideWithMoreRoomIsTaken) {
  // The middle sonars cannot say on which side of the middle the walker is. The robot drives
  // 0.3 m right of the middle of a 2.2 m corridor, the walker 0.1 m right of it: the robot steps
  // to the left, where the wall is farther, as far as it can, and the walker passes.
  const Corridor world = walker_coming(1.1, 5.0, -0.1);
  GiveWay guard;
  const Drive run = drive(world, 20, &guard, 0, -0.3);
  EXPECT_FALSE(run.touched) << run.events;
  EXPECT_NE(run.events.find("near the middle"), std::string::npos) << run.events;
  EXPECT_NE(run.events.find("to the left"), std::string::npos) << run.events;
}

TEST(GiveWay, AWalkerOffToTheSideIsNeverSteppedTowards) {
  // In a 3 m hall the walker comes 0.95 m left of the robot's line, seen nearest by an outer
  // sonar or by the middle ones: the robot never steps to the left, and nothing touches.
  const Corridor world = walker_coming(1.5, 5.0, 0.95);
  GiveWay guard;
  const Drive run = drive(world, 20, &guard);
  EXPECT_FALSE(run.touched) << run.events;
  EXPECT_EQ(run.events.find("to the left"), std::string::npos) << run.events;
  std::printf("walker off to the side: %s", run.events.empty() ? "no step\n" : run.events.c_str());
}

TEST(GiveWay, WallsPostsAndATrolleyAheadAreNotPeopleComing) {
  // A post in the middle (the robot stops before it), posts beside the way entering and leaving
  // the cones, a trolley going the robot's way and a person crossing it: none comes nearer
  // faster than the robot's own travel explains.
  Corridor post;
  post.half_m = 1.0;
  post.posts.push_back({3.0, 0.0, 0.3});
  Corridor beside;
  beside.half_m = 1.2;
  beside.posts = {{1.5, 0.7, 0.2}, {2.6, -0.6, 0.3}, {4.0, 0.5, 0.15}};
  Corridor trolley;
  trolley.half_m = 1.0;
  trolley.oncoming_from_x_m = 1.5;
  trolley.oncoming_mps = 0.2;
  Corridor across;  // a person crossing the way: their echo moves across, not nearer
  across.lane_x_m = 2.5;
  for (const Corridor* world : {&post, &beside, &trolley, &across}) {
    GiveWay guard;
    const Drive run = drive(*world, 15, &guard);
    EXPECT_FALSE(run.acted) << run.events;
    EXPECT_EQ(run.events.find("comes this way"), std::string::npos) << run.events;
  }
}

TEST(GiveWay, AnArcPastTheWallsIsNotAPersonComing) {
  // Turning, the cones sweep the walls and the echoes jump: the heading must be steady.
  Corridor world;
  world.half_m = 1.5;
  world.posts.push_back({2.5, 1.0, 0.4});
  GiveWay guard;
  const Drive run = drive(world, 8, &guard, 0.3);
  EXPECT_FALSE(run.acted) << run.events;
}

TEST(GiveWay, WithNoRoomBesideTheWalkerItIsLeftToTheRestOfTheController) {
  // 1.2 m between the walls: a 0.5 m walker in the middle and a 0.5 m robot 0.15 m from a wall
  // do not fit side by side.
  const Corridor world = walker_coming(0.6, 5.0, 0.0);
  GiveWay guard;
  const Drive run = drive(world, 10, &guard);
  EXPECT_FALSE(run.acted) << run.events;
  EXPECT_NE(run.events.find("no room beside it"), std::string::npos) << run.events;
}

TEST(GiveWayInCore, TakesTheWheelsFirstAndNeedsGoalMode) {
  ControllerConfig config;
  config.give_way = GiveWayConfig{};
  EXPECT_THROW(ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), config),
               std::invalid_argument);
  config.goal = GoalConfig{8, 0};
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config);
  const Corridor world = walker_coming(1.0, 5.0, 0.2);
  Sonars sonars;
  Robot robot;
  bool gave_way = false;
  for (double t = 0; t < 6 && !gave_way; t += 0.1) {
    const SonarSnapshot scan = sonars.sense(world, robot, t);
    core.on_odometry({scan.stamp_ns, robot.x, robot.y, robot.theta});
    const Decision d = core.step(scan, std::nullopt, scan.stamp_ns);
    gave_way = d.reason.find("give way") != std::string::npos;
    robot.x += (d.left_mps + d.right_mps) / 2 * 0.1;
  }
  EXPECT_TRUE(gave_way);
}

}  // namespace
}  // namespace pmesh::fuzzy
