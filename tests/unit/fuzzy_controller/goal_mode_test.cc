// Goal-seeking mode (rules/pioneer_goal.fll, GoalTracker, the core's goal handling): the goal pulls
// the robot its way where the way is open, obstacles still come first, the run ends within reach,
// and without a fresh odometry pose the robot stops. The published rule base is not involved.
#include <gtest/gtest.h>

#include <cmath>

#include "services/fuzzy_controller/controller_core.h"
#include "services/fuzzy_controller/goal_tracker.h"
#include "test_scans.h"

namespace pmesh::fuzzy {
namespace {

using testing::clear_scan;
using testing::kNow;
using testing::scan;

FuzzyEngine goal_engine() {
  return FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES);
}

ControllerCore goal_core(double gx, double gy) {
  ControllerConfig config;
  config.goal = GoalConfig{gx, gy};
  ControllerCore core(goal_engine(), config);
  core.on_odometry({kNow, 0, 0, 0});
  return core;
}

double turn(const Decision& d) {
  return d.right_mps - d.left_mps;  // > 0: turning left
}

TEST(GoalTracker, BearingDistanceAndReach) {
  GoalTracker t(GoalConfig{2, 2});
  EXPECT_FALSE(t.view(kNow));  // no pose yet
  t.on_odometry({kNow, 0, 0, M_PI / 2});
  const auto v = t.view(kNow);
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->bearing_rad, -M_PI / 4, 1e-9);  // facing +y, the goal is to the right
  EXPECT_NEAR(v->distance_m, std::sqrt(8.0), 1e-9);
  EXPECT_FALSE(v->reached);
  EXPECT_FALSE(t.view(kNow + 2'000'000'000));  // the pose is stale after 1 s
  t.on_odometry({kNow, 1.8, 1.9, 0});
  EXPECT_TRUE(t.view(kNow)->reached);
}

TEST(GoalRuleBase, HasFourInputsAndAvoidsLikeThePublishedOneWithTheGoalAhead) {
  FuzzyEngine goal = goal_engine();
  FuzzyEngine published = FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES);
  EXPECT_TRUE(goal.seeks_goal());
  EXPECT_FALSE(published.seeks_goal());
  for (const EngineInputs& in : {EngineInputs{3, 3, 3, 0}, EngineInputs{0.3, 3, 3, 0},
                                 EngineInputs{3, 3, 0.5, 0}, EngineInputs{0.6, 0.6, 1.0, 0}}) {
    const EngineResult a = goal.evaluate(in);
    const EngineResult b = published.evaluate(in);
    EXPECT_NEAR(a.left_mps, b.left_mps, 1e-6) << in.left_front_m << " " << in.front_m;
    EXPECT_NEAR(a.right_mps, b.right_mps, 1e-6);
  }
}

TEST(GoalRuleBase, TheGoalPullsWhereTheWayIsOpenButANearSideStillWins) {
  FuzzyEngine e = goal_engine();
  const EngineResult left = e.evaluate({3, 3, 3, 0.8});
  EXPECT_GT(left.right_mps - left.left_mps, 0.08);
  const EngineResult right = e.evaluate({3, 3, 3, -0.8});
  EXPECT_LT(right.right_mps - right.left_mps, -0.08);
  const EngineResult behind = e.evaluate({3, 3, 3, 2.8});
  EXPECT_GT(behind.right_mps - behind.left_mps, left.right_mps - left.left_mps);
  // The goal to the left, the left side near: it turns away (right), as the published rules do.
  const EngineResult near_left = e.evaluate({0.3, 3, 3, 0.8});
  EXPECT_LT(near_left.right_mps - near_left.left_mps, 0);
  // Blocked ahead with both sides alike: it turns towards the goal's side.
  const EngineResult blocked_right = e.evaluate({3, 3, 0.4, -0.8});
  EXPECT_LT(blocked_right.right_mps - blocked_right.left_mps, -0.1);
}

TEST(GoalMode, CoreSteersTowardsTheGoalAndStopsWithinReach) {
  ControllerCore core = goal_core(2, 2);  // 45 degrees to the left
  Decision d = core.step(clear_scan(), std::nullopt, kNow);
  ASSERT_TRUE(d.goal);
  EXPECT_NEAR(d.goal->bearing_rad, M_PI / 4, 1e-9);
  EXPECT_GT(turn(d), 0.05);
  EXPECT_EQ(d.rules.size(), goal_engine().rule_count());
  core.on_odometry({kNow, 1.9, 1.9, 0});
  d = core.step(clear_scan(), std::nullopt, kNow);
  EXPECT_EQ(d.mode, Mode::Stopped);
  EXPECT_EQ(d.left_mps, 0);
  EXPECT_EQ(d.right_mps, 0);
  EXPECT_NE(d.reason.find("goal reached"), std::string::npos) << d.reason;
  // It stays reached when the robot drifts out again.
  core.on_odometry({kNow, 1.5, 1.5, 0});
  EXPECT_EQ(core.step(clear_scan(), std::nullopt, kNow).mode, Mode::Stopped);
  EXPECT_TRUE(core.goal_reached());
}

TEST(GoalMode, NoFreshPoseStops) {
  ControllerConfig config;
  config.goal = GoalConfig{5, 0};
  ControllerCore core(goal_engine(), config);
  Decision d = core.step(clear_scan(), std::nullopt, kNow);
  EXPECT_EQ(d.mode, Mode::Stopped);
  EXPECT_NE(d.reason.find("odometry"), std::string::npos) << d.reason;
  core.on_odometry({kNow - 3'000'000'000, 0, 0, 0});
  EXPECT_EQ(core.step(clear_scan(), std::nullopt, kNow).mode, Mode::Stopped);
}

TEST(GoalMode, TheTurnHoldStartsTowardsTheGoal) {
  // Blocked ahead, sides alike and forward sonars alike: without a goal the preferred (left)
  // turn; with the goal on the right, the right one.
  const SonarSnapshot blocked = scan({0.85, 0.85, 0.3, 0.3, 0.3, 0.3, 0.85, 0.85});
  ControllerCore core = goal_core(0.5, -3);
  const Decision d = core.step(blocked, std::nullopt, kNow);
  EXPECT_LT(turn(d), 0) << d.reason;
}

TEST(GoalMode, WaitsForABlockedFrontToClearBeforeTurning) {
  ControllerConfig config;
  config.goal = GoalConfig{5, 0};  // straight ahead
  config.wait_when_blocked_s = 3;
  ControllerCore core(goal_engine(), config);
  const int64_t s = 1'000'000'000;
  // The scans and poses of a step at `t`, fresh then.
  auto blocked_at = [](int64_t t) {
    SonarSnapshot b = scan({0.85, 0.85, 0.3, 0.3, 0.3, 0.3, 0.85, 0.85});
    b.stamp_ns = t;
    return b;
  };
  auto clear_at = [](int64_t t) {
    SonarSnapshot c = clear_scan();
    c.stamp_ns = t;
    return c;
  };
  const SonarSnapshot blocked = blocked_at(kNow);
  core.on_odometry({kNow, 0, 0, 0});
  Decision d = core.step(blocked, std::nullopt, kNow);
  EXPECT_EQ(d.left_mps, 0);
  EXPECT_EQ(d.right_mps, 0);
  EXPECT_NE(d.reason.find("waiting"), std::string::npos) << d.reason;
  core.on_odometry({kNow + 2 * s, 0, 0, 0});
  EXPECT_EQ(core.step(blocked_at(kNow + 2 * s), std::nullopt, kNow + 2 * s).left_mps, 0);
  // Still blocked after 3 s: a wall, not a passer-by. The turn hold turns.
  core.on_odometry({kNow + 3 * s, 0, 0, 0});
  d = core.step(blocked_at(kNow + 3 * s), std::nullopt, kNow + 3 * s);
  EXPECT_NE(turn(d), 0) << d.reason;
  // Cleared, then blocked again: a new wait.
  core.on_odometry({kNow + 4 * s, 0, 0, 0});
  core.step(clear_at(kNow + 4 * s), std::nullopt, kNow + 4 * s);
  core.on_odometry({kNow + 5 * s, 0, 0, 0});
  EXPECT_EQ(core.step(blocked_at(kNow + 5 * s), std::nullopt, kNow + 5 * s).right_mps, 0);
  // Off by default: no wait.
  ControllerCore plain = goal_core(5, 0);
  EXPECT_NE(turn(plain.step(blocked, std::nullopt, kNow)), 0);
}

TEST(GoalMode, RuleBaseAndGoalMustAgree) {
  ControllerConfig with_goal;
  with_goal.goal = GoalConfig{1, 1};
  EXPECT_THROW(ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), with_goal),
               RuleBaseError);
  EXPECT_THROW(ControllerCore(goal_engine(), ControllerConfig{}), RuleBaseError);
}

}  // namespace
}  // namespace pmesh::fuzzy
