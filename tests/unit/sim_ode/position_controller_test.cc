// PositionController on an ideal robot: the VelocityController's ramped velocities integrated
// into the odometry pose exactly, no physics. Goals are met within their bands, never overshot.
#include "sim_ode/position_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct IdealRobot {
  VelocityController velocity{400};
  PositionController position;
  OdometryPose pose;

  void tick(double dt) {
    const PositionSetPoints p = position.update(pose, velocity.limits());
    if (p.vel_mm_s) velocity.set_velocity(*p.vel_mm_s);
    if (p.rot_deg_s) velocity.set_rotational_velocity(*p.rot_deg_s);
    velocity.tick(dt);
    pose.theta_rad = std::remainder(pose.theta_rad + velocity.rotational_velocity() * kDeg * dt,
                                    2 * std::numbers::pi);
    pose.x_mm += velocity.velocity() * std::cos(pose.theta_rad) * dt;
    pose.y_mm += velocity.velocity() * std::sin(pose.theta_rad) * dt;
  }
  double heading_deg() const { return pose.theta_rad / kDeg; }
};

TEST(PositionController, HeadReachesTheHeadingWithoutOvershoot) {
  IdealRobot r;
  r.position.head(90);
  double peak = 0, peak_rate = 0;
  for (int i = 0; i < 5000; ++i) {
    r.tick(0.002);
    peak = std::max(peak, r.heading_deg());
    peak_rate = std::max(peak_rate, r.velocity.rotational_velocity());
  }
  EXPECT_NEAR(r.heading_deg(), 90, 0.25);
  EXPECT_LE(peak, 90.0);                           // an ideal robot never passes the goal
  EXPECT_LE(peak_rate, 100.0 + 1e-9);              // SETRV's default
  EXPECT_GT(peak_rate, 50.0);                      // and it really turned at speed, not creeping
  EXPECT_EQ(r.velocity.rotational_velocity(), 0);  // held inside the band: standing still
  ASSERT_TRUE(r.position.heading_goal_rad());
  EXPECT_NEAR(*r.position.heading_goal_rad(), 90 * kDeg, 1e-9);
}

TEST(PositionController, HeadTakesTheShorterWayRound) {
  IdealRobot r;
  r.pose.theta_rad = 170 * kDeg;
  r.position.head(-170);  // 20 degrees counter-clockwise through 180, not 340 clockwise
  double min_rate = 0;
  for (int i = 0; i < 3000; ++i) {
    r.tick(0.002);
    min_rate = std::min(min_rate, r.velocity.rotational_velocity());
  }
  EXPECT_NEAR(std::remainder(r.heading_deg() + 170, 360), 0, 0.25);
  EXPECT_GE(min_rate, 0);
}

TEST(PositionController, SetrvAndSetraShapeTheTurn) {
  IdealRobot r;
  r.velocity.set_max_rotational_velocity(30);
  r.velocity.set_rotational_accel(-20);  // deceleration
  r.position.head(-120);
  double peak_rate = 0, lowest = 0;
  for (int i = 0; i < 10000; ++i) {
    r.tick(0.002);
    peak_rate = std::max(peak_rate, std::abs(r.velocity.rotational_velocity()));
    lowest = std::min(lowest, r.heading_deg());
  }
  EXPECT_LE(peak_rate, 30 + 1e-9);
  EXPECT_NEAR(r.heading_deg(), -120, 0.25);
  EXPECT_GE(lowest, -120.0);
}

TEST(PositionController, DheadTurnsFromTheCurrentHeading) {
  IdealRobot r;
  r.pose.theta_rad = 30 * kDeg;
  r.position.turn_by(-45, r.pose);
  for (int i = 0; i < 3000; ++i)
    r.tick(0.002);
  EXPECT_NEAR(r.heading_deg(), -15, 0.25);
}

TEST(PositionController, MoveTranslatesTheDistanceThenFreesTheAxis) {
  IdealRobot r;
  r.position.move(1000, r.pose);
  double peak = 0;
  for (int i = 0; i < 5000 && r.position.moving(); ++i) {
    r.tick(0.002);
    peak = std::max(peak, r.pose.x_mm);
  }
  EXPECT_FALSE(r.position.moving());
  for (int i = 0; i < 500; ++i)
    r.tick(0.002);  // let the last set point ramp out
  EXPECT_NEAR(r.pose.x_mm, 1000, 3);
  EXPECT_LE(peak, 1000.5);
  EXPECT_EQ(r.velocity.velocity(), 0);
  EXPECT_NEAR(r.pose.y_mm, 0, 1e-9);
}

TEST(PositionController, BackwardMoveAndSetvLimit) {
  IdealRobot r;
  r.velocity.set_max_velocity(200);
  r.position.move(-500, r.pose);
  double fastest = 0;
  for (int i = 0; i < 5000; ++i) {
    r.tick(0.002);
    fastest = std::min(fastest, r.velocity.velocity());
  }
  EXPECT_NEAR(r.pose.x_mm, -500, 3);
  EXPECT_GE(fastest, -200 - 1e-9);
}

TEST(PositionController, CancelledAxesAreLeftToTheVelocityCommands) {
  PositionController p;
  const MotionLimits limits;
  p.head(90);
  p.move(500, {});
  PositionSetPoints s = p.update({}, limits);
  EXPECT_TRUE(s.rot_deg_s && *s.rot_deg_s > 0);
  EXPECT_TRUE(s.vel_mm_s && *s.vel_mm_s > 0);
  p.cancel_translation();  // a VEL came
  s = p.update({}, limits);
  EXPECT_FALSE(s.vel_mm_s);
  EXPECT_TRUE(s.rot_deg_s);
  p.cancel_rotation();  // an RVEL came
  s = p.update({}, limits);
  EXPECT_FALSE(s.rot_deg_s);
  EXPECT_FALSE(p.heading_goal_rad());
}

TEST(PositionController, TheLatestHeadingWins) {
  IdealRobot r;
  r.position.head(90);
  for (int i = 0; i < 200; ++i)
    r.tick(0.002);
  r.position.head(-30);  // change of mind halfway: turns back, no stop in between needed
  for (int i = 0; i < 5000; ++i)
    r.tick(0.002);
  EXPECT_NEAR(r.heading_deg(), -30, 0.25);
}

}  // namespace
}  // namespace pmesh::sim
