#include "sim_ode/velocity_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {

WheelTargets run(VelocityController& c, double seconds) {
  WheelTargets t;
  for (int i = 0; i < static_cast<int>(seconds * 1000 + 0.5); ++i)
    t = c.tick(0.001);
  return t;
}

TEST(VelocityController, RampsAtTheAccelerationLimit) {
  VelocityController c(400);
  c.set_velocity(300);
  run(c, 0.5);
  EXPECT_NEAR(c.velocity(), 150, 1e-6);  // 300 mm/s^2
  const WheelTargets t = run(c, 1.0);
  EXPECT_NEAR(c.velocity(), 300, 1e-9);
  EXPECT_NEAR(t.left_mm_s, 300, 1e-9);
  EXPECT_NEAR(t.right_mm_s, 300, 1e-9);
}

TEST(VelocityController, SpeedLimitsAndSetv) {
  VelocityController c(400);
  c.set_velocity(5000);
  EXPECT_EQ(c.velocity_setpoint(), 700);
  c.set_max_velocity(2000);  // above the top speed: capped there
  c.set_velocity(5000);
  EXPECT_EQ(c.velocity_setpoint(), 1200);
  c.set_max_velocity(250);
  EXPECT_EQ(c.velocity_setpoint(), 250);
  c.set_rotational_velocity(-500);
  EXPECT_EQ(c.rotational_setpoint(), -100);
}

TEST(VelocityController, SetaChangesAccelerationAndDeceleration) {
  VelocityController c(400);
  c.set_translational_accel(600);
  c.set_translational_accel(-100);
  c.set_velocity(600);
  run(c, 0.5);
  EXPECT_NEAR(c.velocity(), 300, 1e-6);
  run(c, 1.0);
  c.set_velocity(0);
  run(c, 1.0);
  EXPECT_NEAR(c.velocity(), 500, 1e-6);  // slowing at 100 mm/s^2
}

TEST(VelocityController, RotationSplitsIntoOppositeWheels) {
  VelocityController c(400);
  c.set_rotational_velocity(90);
  const WheelTargets t = run(c, 2.0);
  const double half = 90 * std::numbers::pi / 180 * 400 / 2;
  EXPECT_NEAR(t.right_mm_s, half, 1e-6);
  EXPECT_NEAR(t.left_mm_s, -half, 1e-6);
}

TEST(VelocityController, Vel2AndStopAndHalt) {
  VelocityController c(400);
  c.set_wheel_velocities(100, 300);
  EXPECT_NEAR(c.velocity_setpoint(), 200, 1e-9);
  EXPECT_NEAR(c.rotational_setpoint(), 200.0 / 400 * 180 / std::numbers::pi, 1e-9);
  run(c, 3.0);
  c.stop();
  EXPECT_EQ(c.velocity_setpoint(), 0);
  EXPECT_GT(c.velocity(), 0);  // still ramping down
  c.halt();
  EXPECT_EQ(c.velocity(), 0);
  EXPECT_EQ(c.rotational_velocity(), 0);
}

}  // namespace
}  // namespace pmesh::sim
