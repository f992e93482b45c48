// TurnClearance and the core's --turn-clearance / --back-off: a turn in place must not swing a
// corner into something beside the robot that the three inputs do not see, and a robot stopped
// by the emergency stop may back off only with the rear clear.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/turn_clearance.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::ring;
constexpr std::array<double, 8> kClear = {5, 5, 5, 5, 5, 5, 5, 5};

TEST(TurnClearance, NothingNearEveryTurnIsClear) {
  const TurnClearance tc;
  const TurnPlan p = tc.plan(ring(kClear, kClear), +1);
  EXPECT_EQ(p.action, TurnPlan::Action::Turn);
  EXPECT_EQ(p.direction, +1);
  EXPECT_EQ(tc.plan(ring(kClear, kClear), -1).direction, -1);
}

TEST(TurnClearance, ABoxBesideTheFrontLeftForbidsTheLeftTurn) {
  // Sonar 0 (left, 90 degrees) sees something 0.2 m away: about 9 cm from the body's left side,
  // beside its front half. Turning left swings the front-left corner into it; turning right
  // swings that corner away.
  std::array<double, 8> front = kClear;
  front[0] = 0.2;
  const TurnClearance tc;
  const auto points = tc.echo_points(ring(front, kClear));
  ASSERT_EQ(points.size(), 3u);
  EXPECT_LT(tc.free_angle(points, +1), tc.config().check_angle_rad);
  EXPECT_GE(tc.free_angle(points, -1), tc.config().check_angle_rad);
  ASSERT_TRUE(tc.first_blocker(points, +1));
  EXPECT_GT(tc.first_blocker(points, +1)->x, 0);  // ahead of the centre
  // The left turn is wanted: back off first (the rear is clear), so the turn is freed ...
  EXPECT_EQ(tc.plan(ring(front, kClear), +1).action, TurnPlan::Action::Reverse);
  // ... and with the rear blocked, turn right instead.
  std::array<double, 8> rear = kClear;
  rear[3] = 0.2;  // sonar 11, straight behind
  const TurnPlan p = tc.plan(ring(front, rear), +1);
  EXPECT_EQ(p.action, TurnPlan::Action::Turn);
  EXPECT_EQ(p.direction, -1);
  // The right turn is clear as it is.
  EXPECT_EQ(tc.plan(ring(front, kClear), -1).direction, -1);
}

TEST(TurnClearance, ABoxBesideTheRearLeftIsLeftBehindByMovingForward) {
  // Sonar 15 (the rear left, 90 degrees) sees something 0.17 m away: a right turn swings the
  // rear-left corner into it. With room ahead the robot moves forward first.
  std::array<double, 8> rear = kClear;
  rear[7] = 0.17;
  const TurnClearance tc;
  EXPECT_EQ(tc.plan(ring(kClear, rear), -1).action, TurnPlan::Action::Forward);
  std::array<double, 8> front = kClear;
  front[3] = front[4] = 0.4;  // no room ahead: turn left instead
  const TurnPlan p = tc.plan(ring(front, rear), -1);
  EXPECT_EQ(p.action, TurnPlan::Action::Turn);
  EXPECT_EQ(p.direction, +1);
}

TEST(TurnClearance, AWallAlongTheSideAndAheadBacksOffOrStandsWhenTheRearIsBlocked) {
  // The left side close along its whole length (sonars 0 and 15) and the front-left corner
  // (sonar 1) near: no turn is clear either way.
  std::array<double, 8> front = kClear, rear = kClear;
  front[0] = 0.2;
  front[1] = 0.2;
  rear[7] = 0.2;  // sonar 15, the rear left
  const TurnClearance tc;
  EXPECT_EQ(tc.plan(ring(front, rear), +1).action, TurnPlan::Action::Reverse);
  rear[3] = rear[4] = 0.2;  // sonars 11 and 12, straight behind
  EXPECT_EQ(tc.plan(ring(front, rear), +1).action, TurnPlan::Action::Stand);
}

TEST(TurnClearance, PointsInsideTheBodyAreNotObstacles) {
  const TurnClearance tc;
  EXPECT_GE(tc.free_angle({{0.1, 0.1}, {-0.2, -0.2}}, +1), tc.config().check_angle_rad);
  // Inside the margin round the body: any turn meets it at once.
  EXPECT_EQ(tc.free_angle({{0.0, 0.28}}, +1), 0.0);
  EXPECT_EQ(tc.free_angle({{0.0, 0.28}}, -1), 0.0);
}

TEST(TurnClearance, RearClearNeedsFreshRearReadings) {
  const TurnClearance tc;
  EXPECT_TRUE(tc.rear_clear(ring(kClear, kClear)));
  EXPECT_FALSE(tc.rear_clear(testing::scan({5, 5, 5, 5, 5, 5, 5, 5})));  // no rear ring at all
}

// The core: the front blocked, the sides alike, the right forward sonars more open (so the turn
// hold turns right), and the rear left (sonar 15) near the body.
SonarSnapshot blocked_with_rear_left_near(double left_forward_m) {
  std::array<double, 8> front = {2, 2, left_forward_m, left_forward_m, 0.8, 0.8, 2, 2};
  std::array<double, 8> rear = kClear;
  rear[7] = 0.17;
  return ring(front, rear);
}

double turn(const Decision& d) {
  return d.right_mps - d.left_mps;
}  // > 0: left

TEST(TurnClearanceCore, ATurnThatWouldSwingACornerIntoAnEchoIsFreedFirstOrGoesTheOtherWay) {
  const SonarSnapshot roomy = blocked_with_rear_left_near(0.5);
  ControllerCore plain(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES));
  const Decision without = plain.step(roomy, std::nullopt, testing::kNow);
  ASSERT_LT(turn(without), 0) << without.reason;  // the premise: the turn hold turns right

  ControllerConfig config;
  config.turn_clearance = TurnClearanceConfig{};
  ControllerCore guarded(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), config);
  const Decision forward = guarded.step(roomy, std::nullopt, testing::kNow);
  EXPECT_GT(forward.left_mps, 0) << forward.reason;
  EXPECT_DOUBLE_EQ(forward.left_mps, forward.right_mps);
  EXPECT_NE(forward.reason.find("moving forward first"), std::string::npos) << forward.reason;

  // No room ahead (under 0.45 m on the forward sonars): the turn goes left, and stays left while
  // the blockage lasts (the turn hold took the new direction).
  ControllerCore tight(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), config);
  const SonarSnapshot cramped = blocked_with_rear_left_near(0.4);
  const Decision with = tight.step(cramped, std::nullopt, testing::kNow);
  EXPECT_GT(turn(with), 0) << with.reason;
  EXPECT_NE(with.reason.find("swing a corner"), std::string::npos) << with.reason;
  const Decision next = tight.step(cramped, std::nullopt, testing::kNow + 100'000'000);
  EXPECT_GT(turn(next), 0) << next.reason;
}

TEST(TurnClearanceCore, BackOffFromAnEmergencyStopOnlyWithTheRearClear) {
  std::array<double, 8> front = {2, 2, 2, 0.2, 0.2, 2, 2, 2};  // under the 0.25 m stop
  ControllerConfig config;
  config.back_off_from_emergency = true;
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), config);
  const Decision d = core.step(ring(front, kClear), std::nullopt, testing::kNow);
  EXPECT_EQ(d.mode, Mode::Emergency);
  EXPECT_LT(d.left_mps, 0);
  EXPECT_DOUBLE_EQ(d.left_mps, d.right_mps);
  std::array<double, 8> rear = kClear;
  rear[4] = 0.2;  // sonar 12, straight behind
  const Decision boxed = core.step(ring(front, rear), std::nullopt, testing::kNow + 100'000'000);
  EXPECT_EQ(boxed.mode, Mode::Emergency);
  EXPECT_EQ(boxed.left_mps, 0);
  EXPECT_EQ(boxed.right_mps, 0);
  // Without the option the published emergency stop stands still.
  ControllerCore plain(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES));
  const Decision still = plain.step(ring(front, kClear), std::nullopt, testing::kNow);
  EXPECT_EQ(still.left_mps, 0);
  EXPECT_EQ(still.right_mps, 0);
}

}  // namespace
}  // namespace pmesh::fuzzy
