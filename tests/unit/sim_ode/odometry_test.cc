#include "sim_ode/odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {

TEST(Odometry, StraightAndTurning) {
  Odometry o(400);
  for (int i = 0; i < 1000; ++i)
    o.integrate(300, 300, 0.001);
  EXPECT_NEAR(o.x_mm(), 300, 1e-6);
  EXPECT_NEAR(o.y_mm(), 0, 1e-9);
  // Turning in place a quarter turn: wheels at +-v with v = w * track / 2.
  const double v = std::numbers::pi / 2 * 200;  // a quarter turn in one second
  for (int i = 0; i < 1000; ++i)
    o.integrate(-v, v, 0.001);
  EXPECT_NEAR(o.theta_rad(), std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(o.x_mm(), 300, 1e-6);
  for (int i = 0; i < 1000; ++i)
    o.integrate(100, 100, 0.001);
  EXPECT_NEAR(o.y_mm(), 100, 1e-6);
  EXPECT_NEAR(o.distance_mm(), 400, 1e-6);
}

TEST(Odometry, ArcEndsWhereGeometrySays) {
  // Left 100, right 300 mm/s on a 400 mm track: radius 400 mm, 0.5 rad/s.
  Odometry o(400);
  for (int i = 0; i < 3141; ++i)
    o.integrate(100, 300, 0.001);  // about pi/2 rad
  EXPECT_NEAR(o.theta_rad(), 3.141 * 0.5, 1e-6);
  EXPECT_NEAR(o.x_mm(), 400 * std::sin(3.141 * 0.5), 0.01);
  EXPECT_NEAR(o.y_mm(), 400 * (1 - std::cos(3.141 * 0.5)), 0.01);
  o.reset();
  EXPECT_EQ(o.x_mm(), 0);
  EXPECT_EQ(o.theta_rad(), 0);
}

}  // namespace
}  // namespace pmesh::sim
