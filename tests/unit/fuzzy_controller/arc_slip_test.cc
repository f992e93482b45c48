// ArcSlipCorrection (goal mode's --odometry-arc-slip): an arc's turn carries the pose sideways,
// to the outside of the turn, by the turn times the distance of the turning point ahead; a turn
// on the spot and a straight run leave it as the odometry gave it; the core corrects the pose
// before the goal reads it.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "services/fuzzy_controller/arc_slip.h"
#include "services/fuzzy_controller/controller_core.h"

namespace pmesh::fuzzy {
namespace {

// The odometry of an arc of radius r from (0, 0) facing +x, turned left by `turn` so far.
OdometrySnapshot on_arc(double r, double turn) {
  return {0, r * std::sin(turn), r * (1 - std::cos(turn)), turn};
}

TEST(ArcSlipCorrection, AQuarterArcLeftIsShiftedOutwardsByTheTurnTimesTheTurningPointsDistance) {
  ArcSlipCorrection slip({0.1, 0.1});
  const int n = 90;
  OdometrySnapshot last{};
  for (int k = 0; k <= n; ++k)
    last = slip.apply(on_arc(1.0, M_PI / 2 * k / n));
  // Turning left about a point 0.1 m ahead: the centre ends 0.1 m on and 0.1 m to the right of
  // where the odometry put it (the sum of 0.1 * dtheta to the right of each step's heading).
  EXPECT_NEAR(slip.shift_x_m(), 0.1, 1e-3);
  EXPECT_NEAR(slip.shift_y_m(), -0.1, 1e-3);
  const OdometrySnapshot raw = on_arc(1.0, M_PI / 2);
  EXPECT_NEAR(last.x_m, raw.x_m + 0.1, 1e-3);
  EXPECT_NEAR(last.y_m, raw.y_m - 0.1, 1e-3);
  EXPECT_DOUBLE_EQ(last.theta_rad, raw.theta_rad);  // the heading is the gyro's or the wheels'
}

TEST(ArcSlipCorrection, ATurnOnTheSpotAndAStraightRunAreLeftAlone) {
  ArcSlipCorrection slip({0.1, 0.1});
  for (int k = 0; k <= 30; ++k)
    slip.apply({0, 0.002 * k, 0, 0.05 * k});  // 1.5 rad, 6 cm
  EXPECT_DOUBLE_EQ(slip.shift_x_m(), 0);
  EXPECT_DOUBLE_EQ(slip.shift_y_m(), 0);
  OdometrySnapshot last{};
  for (int k = 0; k <= 30; ++k)
    last = slip.apply({0, 0.06 + 0.05 * k, 0, 1.5});
  EXPECT_DOUBLE_EQ(slip.shift_x_m(), 0);
  EXPECT_DOUBLE_EQ(last.x_m, 0.06 + 1.5);
}

TEST(ArcSlipCorrection, TheCoreCorrectsThePoseTheGoalSees) {
  ControllerConfig config;
  config.arc_slip = ArcSlipConfig{0.1, 0.1};
  EXPECT_THROW(ControllerCore(FuzzyEngine::from_file(PMESH_FUZZY_DEFAULT_RULES), config),
               std::invalid_argument);  // goal mode only
  config.goal = GoalConfig{5, 0};
  ControllerCore core(FuzzyEngine::from_file(PMESH_FUZZY_GOAL_RULES), config);
  for (int k = 0; k <= 90; ++k)
    core.on_odometry(on_arc(1.0, M_PI / 2 * k / 90));
  ASSERT_NE(core.arc_slip(), nullptr);
  EXPECT_NEAR(core.arc_slip()->shift_x_m(), 0.1, 1e-3);
  EXPECT_NEAR(core.arc_slip()->shift_y_m(), -0.1, 1e-3);
}

}  // namespace
}  // namespace pmesh::fuzzy
