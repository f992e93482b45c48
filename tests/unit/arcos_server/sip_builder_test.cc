// Telemetry to SIP in robot units, values worked out by hand.
#include "sim_ode/arcos_server/internal/sip_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace pmesh::sim::internal {
namespace {

TEST(SipBuilder, UnitsAndFlags) {
  RobotTelemetry t;
  t.odom_x_mm = 1000;  // 1000 / 0.465 = 2150.54 -> 2151
  t.odom_y_mm = -1;    // -2.15 -> -2 -> low 15 bits of two's complement: 0x7FFE
  t.odom_theta_rad = std::numbers::pi / 2;  // a quarter turn: 1024
  t.left_mm_s = 299.6;                      // 300
  t.right_mm_s = -310.4;                    // -310
  t.rot_vel_deg_s = -12.34;                 // -123 tenths
  t.battery_v = 12.54;                      // 125 tenths
  t.left_stalled = true;                    // bit 0
  t.motors_enabled = true;                  // flags bit 0
  t.sonar_enabled = true;                   // flags bits 1 and 2 (front and rear arrays)
  t.moving = true;
  t.sonars_fired = {{3, 1000.4}, {4, 5000}, {3, 990}};  // sonar 3 twice: the latest counts
  const arcos::StandardSip s = build_sip(t, {0.465});
  EXPECT_TRUE(s.moving);
  EXPECT_EQ(s.x, 2151);
  EXPECT_EQ(s.y, 0x7FFE);
  EXPECT_EQ(s.heading, 1024);
  EXPECT_EQ(s.control, 1024);
  EXPECT_EQ(s.compass, 45);  // 90 degrees in 2-degree units
  EXPECT_EQ(s.left_vel, 300);
  EXPECT_EQ(s.right_vel, -310);
  EXPECT_EQ(s.battery, 125);
  EXPECT_EQ(s.battery_x10, 125);
  EXPECT_EQ(s.stall_bumpers, 0x0001);
  EXPECT_EQ(s.flags, 0x0007);
  EXPECT_EQ(s.rot_vel, -123);
  ASSERT_EQ(s.sonars.size(), 2u);
  EXPECT_EQ(s.sonars[0].index, 3);
  EXPECT_EQ(s.sonars[0].range, 990);
  EXPECT_EQ(s.sonars[1].index, 4);
  EXPECT_EQ(s.sonars[1].range, 5000);
}

TEST(SipBuilder, BumpersStallsAndTheHeadingGoal) {
  RobotTelemetry t;
  t.right_stalled = true;     // bit 8
  t.front_bumpers = 0b00101;  // segments 0 and 2: bits 9 and 11
  t.rear_bumpers = 0b10000;   // segment 4: bit 5
  t.odom_theta_rad = 0;
  t.heading_goal_rad = -std::numbers::pi / 2;  // held goal: the control heading, 3072
  t.sonars_fired = {{12, 800}, {3, 900}};
  const arcos::StandardSip s = build_sip(t, {0.465});
  EXPECT_EQ(s.stall_bumpers, 0x0100 | 0x0200 | 0x0800 | 0x0020);
  EXPECT_EQ(s.heading, 0);
  EXPECT_EQ(s.control, 3072);
  ASSERT_EQ(s.sonars.size(), 2u);  // the rear ring's numbers go through as they are
  EXPECT_EQ(s.sonars[0].index, 12);
}

TEST(SipBuilder, PositionWrapsAtFifteenBits) {
  RobotTelemetry t;
  t.odom_x_mm = 32768 * 0.465;        // exactly 32768 counts -> 0
  t.odom_y_mm = (32768 + 5) * 0.465;  // 5
  const arcos::StandardSip s = build_sip(t, {0.465});
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(s.y, 5);
}

TEST(SipBuilder, HeadingIsNormalisedToOneTurn) {
  RobotTelemetry t;
  t.odom_theta_rad = -std::numbers::pi / 2;  // -1024 -> 3072
  EXPECT_EQ(build_sip(t, {0.465}).heading, 3072);
  t.odom_theta_rad = 5 * std::numbers::pi;  // 2.5 turns -> half a turn: 2048
  EXPECT_EQ(build_sip(t, {0.465}).heading, 2048);
  t.right_stalled = true;
  t.left_stalled = false;
  EXPECT_EQ(build_sip(t, {0.465}).stall_bumpers, 0x0100);
}

TEST(SipBuilder, AbsurdValuesAreClampedNotUndefined) {
  RobotTelemetry t;
  t.odom_x_mm = std::numeric_limits<double>::quiet_NaN();
  t.odom_theta_rad = std::numeric_limits<double>::infinity();
  t.left_mm_s = 1e9;
  t.right_mm_s = -1e9;
  t.battery_v = -3;
  t.sonars_fired = {{0, -5}, {1, 1e7}};
  const arcos::StandardSip s = build_sip(t, {0.465});
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(s.heading, 0);
  EXPECT_EQ(s.left_vel, 32767);
  EXPECT_EQ(s.right_vel, -32768);
  EXPECT_EQ(s.battery, 0);
  EXPECT_EQ(s.sonars[0].range, 0);
  EXPECT_EQ(s.sonars[1].range, 65535);
  EXPECT_FALSE(s.moving);
}

}  // namespace
}  // namespace pmesh::sim::internal
