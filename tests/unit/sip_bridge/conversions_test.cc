// Unit conversions of the bridge: VEL2 packing (byte order, rounding, clamping), odometry
// wrap-around, and the sonar ring's bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "services/arcos/command.h"
#include "services/sip_bridge/odometry.h"
#include "services/sip_bridge/sonar_tracker.h"
#include "services/sip_bridge/vel2.h"

namespace pmesh::sip_bridge {
namespace {

using std::chrono::milliseconds;

struct Vel2Case {
  double left, right;
  int left_units, right_units;
  bool clamped;
};

TEST(Vel2, PacksRoundsAndClampsLikeTheHandVectors) {
  const RobotParameters p3at;
  const Vel2Case cases[] = {
      {0.0, 0.0, 0, 0, false},         {0.1, -0.1, 5, -5, false},
      {0.345, -0.355, 17, -18, false},  // 17.25 -> 17, -17.75 -> -18: to nearest
      {0.031, -0.031, 2, -2, false},    // 1.55 -> 2
      {0.029, 0.009, 1, 0, false},      // 1.45 -> 1, 0.45 -> 0
      {0.7, -0.7, 35, -35, false},      // exactly the top speed
      {0.71, 0.0, 35, 0, true},         // beyond: clamped to the top speed, not to 36
      {-3.0, 9.0, -35, 35, true},       // far beyond: clamped, never wrapped
  };
  for (const auto& c : cases) {
    const Vel2 v = pack_vel2(c.left, c.right, p3at);
    EXPECT_EQ(v.left_units, c.left_units) << c.left;
    EXPECT_EQ(v.right_units, c.right_units) << c.right;
    EXPECT_EQ(v.clamped, c.clamped) << c.left << " " << c.right;
    EXPECT_DOUBLE_EQ(v.left_mps, c.left_units * 0.02);
    EXPECT_DOUBLE_EQ(v.right_mps, c.right_units * 0.02);
    // What the robot decodes from the argument is what was packed.
    const arcos::Vel2Wheels w = arcos::vel2_wheels(v.argument());
    EXPECT_EQ(w.left, c.left_units);
    EXPECT_EQ(w.right, c.right_units);
  }
}

TEST(Vel2, ArgumentIsLeftHighRightLowAsASignedWord) {
  const RobotParameters p3at;
  EXPECT_EQ(pack_vel2(0.1, 0.2, p3at).argument(), (5 << 8) | 10);       // 0x050A
  EXPECT_EQ(pack_vel2(-0.02, 0.02, p3at).argument(), -255);             // 0xFF01 as int16
  EXPECT_EQ(pack_vel2(0.02, -0.02, p3at).argument(), (1 << 8) | 0xFF);  // 0x01FF
  const auto payload =
      arcos::command_payload(arcos::Cmd::Vel2, pack_vel2(-0.02, 0.02, p3at).argument());
  EXPECT_EQ(payload, (std::vector<uint8_t>{32, arcos::kArgNegative, 0xFF, 0x00}));
}

TEST(Vel2, ByteRangeBoundsAFastRobot) {
  RobotParameters fast;
  fast.max_wheel_speed_mps = 5.0;  // 250 units: more than a signed byte holds
  const Vel2 v = pack_vel2(3.0, -3.0, fast);
  EXPECT_EQ(v.left_units, 127);
  EXPECT_EQ(v.right_units, -127);
  EXPECT_TRUE(v.clamped);
  const Vel2 ok = pack_vel2(2.5, -2.5, fast);
  EXPECT_EQ(ok.left_units, 125);
  EXPECT_FALSE(ok.clamped);
}

TEST(Odometry, WrappedDeltaTakesTheShortWayRound) {
  EXPECT_EQ(wrapped_delta15(100, 130), 30);
  EXPECT_EQ(wrapped_delta15(32760, 5), 13);   // forward through the wrap
  EXPECT_EQ(wrapped_delta15(5, 32760), -13);  // backward through the wrap
  EXPECT_EQ(wrapped_delta15(0, 16383), 16383);
  EXPECT_EQ(wrapped_delta15(0, 16384), -16384);
  EXPECT_EQ(wrapped_delta15(0x8000 | 7, 9), 2);  // the 16th bit is not part of the counter
}

TEST(Odometry, ConvertsUnitsAndUnwrapsIntoAContinuousPose) {
  const RobotParameters p3at;
  Odometry odo(p3at);
  Pose2 p = odo.update(1000, 2000, 1024);  // a quarter turn
  EXPECT_NEAR(p.x_m, 1000 * 0.465e-3, 1e-12);
  EXPECT_NEAR(p.y_m, 2000 * 0.465e-3, 1e-12);
  EXPECT_NEAR(p.theta_rad, std::numbers::pi / 2, 1e-12);

  // Drive forward in x steps of 4000 ticks: past the 15-bit counter's end, twice.
  uint16_t raw = 1000;
  for (int i = 0; i < 20; ++i) {
    raw = static_cast<uint16_t>((raw + 4000) & 0x7FFF);
    p = odo.update(raw, 2000, 1024);
  }
  EXPECT_NEAR(p.x_m, (1000 + 20 * 4000) * 0.465e-3, 1e-9);  // 37.7 m, far beyond +-7.6 m
  EXPECT_NEAR(p.y_m, 2000 * 0.465e-3, 1e-12);
  // And back again, past zero into negative x.
  for (int i = 0; i < 25; ++i) {
    raw = static_cast<uint16_t>((raw - 4000) & 0x7FFF);
    p = odo.update(raw, 2000, 1024);
  }
  EXPECT_NEAR(p.x_m, (1000 - 5 * 4000) * 0.465e-3, 1e-9);
}

TEST(Odometry, FirstReadingIsSignedAndResetFollowsTheRobot) {
  const RobotParameters p3at;
  Odometry odo(p3at);
  // A robot that backed up 10 ticks from its origin reports 32758.
  EXPECT_NEAR(odo.update(32758, 0, 0).x_m, -10 * 0.465e-3, 1e-12);
  odo.update(100, 0, 0);  // a jump, taken the short way
  odo.reset();            // a restarted robot: start from its own value again
  EXPECT_NEAR(odo.update(50, 0, 0).x_m, 50 * 0.465e-3, 1e-12);
}

TEST(Odometry, HeadingIsNormalisedToMinusPiPi) {
  const RobotParameters p3at;
  Odometry odo(p3at);
  EXPECT_NEAR(p3at.angle_conv_factor, 0.001534, 1e-6);  // ARIA's rounded AngleConvFactor
  EXPECT_NEAR(odo.update(0, 0, 3072).theta_rad, -std::numbers::pi / 2, 1e-9);  // 3/4 turn = -1/4
  EXPECT_NEAR(odo.update(0, 0, -1024).theta_rad, -std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(odo.update(0, 0, 4096).theta_rad, 0, 1e-9);
  EXPECT_NEAR(odo.update(0, 0, 4096 + 512).theta_rad, std::numbers::pi / 4, 1e-9);
  EXPECT_DOUBLE_EQ(odo.update(0, 0, 2048).theta_rad, std::numbers::pi);  // (-pi, pi]: never -pi
  EXPECT_DOUBLE_EQ(odo.update(0, 0, -2048).theta_rad, std::numbers::pi);
  EXPECT_DOUBLE_EQ(normalize_angle(-std::numbers::pi), std::numbers::pi);
}

TEST(SonarTracker, KeepsTheLatestOfEachSonarWithItsAge) {
  const RobotParameters p3at;
  SonarTracker tracker(p3at);
  const auto t0 = std::chrono::steady_clock::time_point{} + std::chrono::seconds(100);
  tracker.reset(t0);
  const arcos::SonarRange first[] = {{3, 1000}, {4, 1020}};
  tracker.update(first, t0 + milliseconds(100));
  const arcos::SonarRange second[] = {{4, 990}, {0, 5000}, {7, 6000}, {12, 1500}, {16, 100}};
  tracker.update(second, t0 + milliseconds(200));

  const auto scan = tracker.scan(t0 + milliseconds(300));
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_EQ(scan[i].index, i);
    EXPECT_DOUBLE_EQ(scan[i].pose.x_m, p3at.sonars[i].x_m);
  }
  EXPECT_TRUE(scan[3].echo);
  EXPECT_DOUBLE_EQ(scan[3].range_m, 1.0);
  EXPECT_NEAR(scan[3].age_s, 0.2, 1e-9);  // from the first SIP, kept
  EXPECT_DOUBLE_EQ(scan[4].range_m, 0.99);
  EXPECT_NEAR(scan[4].age_s, 0.1, 1e-9);
  // 5000 mm and more: no echo, at max range.
  EXPECT_FALSE(scan[0].echo);
  EXPECT_DOUBLE_EQ(scan[0].range_m, 5.0);
  EXPECT_FALSE(scan[7].echo);
  EXPECT_DOUBLE_EQ(scan[7].range_m, 5.0);
  // Never fired since the link came up: no echo, aged since then.
  EXPECT_FALSE(scan[5].echo);
  EXPECT_DOUBLE_EQ(scan[5].range_m, 5.0);
  EXPECT_NEAR(scan[5].age_s, 0.3, 1e-9);
  EXPECT_EQ(tracker.unknown_indices(), 1u);
  EXPECT_NEAR(scan[3].pose.heading_rad, 10 * std::numbers::pi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(scan[6].pose.y_m, -0.119);
  // The rear ring: sonar 12 looks back and to the left.
  ASSERT_EQ(scan.size(), 16u);
  EXPECT_TRUE(scan[12].echo);
  EXPECT_DOUBLE_EQ(scan[12].range_m, 1.5);
  EXPECT_DOUBLE_EQ(scan[12].pose.x_m, -0.241);
  EXPECT_NEAR(scan[12].pose.heading_rad, 170 * std::numbers::pi / 180, 1e-12);
  EXPECT_FALSE(scan[15].echo);
}

}  // namespace
}  // namespace pmesh::sip_bridge
