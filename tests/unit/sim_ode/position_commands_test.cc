// HEAD, DHEAD and MOVE on the simulated robot (ODE physics, odometry from its wheels), judged as
// an ARCOS client judges them: from the odometry pose a SIP reports every 100 simulated ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "sim_ode/simulation.h"

namespace pmesh::sim {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;

WorldSpec open_floor() {
  WorldSpec w;
  w.name = "open";
  return w;
}

// Runs `seconds` of simulated time, calling `sip` with each 100 ms telemetry sample.
void run_sips(Simulation& sim, double seconds,
              const std::function<void(const RobotTelemetry&)>& sip) {
  for (int i = 0; i < static_cast<int>(seconds * 10 + 0.5); ++i) {
    sim.run_for(0.1);
    sip(sim.take_telemetry());
  }
}

TEST(PositionCommands, HeadTo90ReachesItWithinADegreeAndStaysThere) {
  Simulation sim(open_floor());
  sim.set_heading(90);
  double peak = 0;
  double reached_at = -1;
  run_sips(sim, 6, [&](const RobotTelemetry& t) {
    const double h = t.odom_theta_rad * kDeg;
    peak = std::max(peak, h);
    if (reached_at < 0 && std::abs(h - 90) <= 1) reached_at = sim.sim_seconds();
  });
  const RobotTelemetry last = sim.take_telemetry();
  std::printf("HEAD 90: reached +-1 deg at %.1f s, peak %.2f deg, final %.2f deg\n", reached_at,
              peak, last.odom_theta_rad * kDeg);
  ASSERT_GT(reached_at, 0);
  EXPECT_LT(reached_at, 3.0);  // 90 degrees at up to 100 deg/s and 100 deg/s^2: under 2 s
  EXPECT_LE(peak, 91.0);
  EXPECT_NEAR(last.odom_theta_rad * kDeg, 90, 1.0);
  EXPECT_FALSE(last.moving);
  ASSERT_TRUE(last.heading_goal_rad);
  // It turned in place.
  EXPECT_LT(std::hypot(last.odom_x_mm, last.odom_y_mm), 20);
}

TEST(PositionCommands, DheadTurnsByTheAngleClockwiseToo) {
  Simulation sim(open_floor());
  sim.set_heading(30);
  sim.run_for(3);
  const double start = sim.take_telemetry().odom_theta_rad * kDeg;
  sim.turn_by(-75);
  double lowest = start;
  run_sips(sim, 5,
           [&](const RobotTelemetry& t) { lowest = std::min(lowest, t.odom_theta_rad * kDeg); });
  const double final_deg = sim.take_telemetry().odom_theta_rad * kDeg;
  std::printf("DHEAD -75 from %.2f: lowest %.2f, final %.2f deg\n", start, lowest, final_deg);
  EXPECT_NEAR(final_deg, start - 75, 1.0);
  EXPECT_GE(lowest, start - 76);
}

TEST(PositionCommands, MoveGoesTheDistanceWithoutOvershoot) {
  Simulation sim(open_floor());
  sim.move_distance(1000);
  double peak = 0;
  run_sips(sim, 7, [&](const RobotTelemetry& t) { peak = std::max(peak, t.odom_x_mm); });
  const RobotTelemetry last = sim.take_telemetry();
  std::printf("MOVE 1000: peak %.1f mm, final %.1f mm, y %.1f mm\n", peak, last.odom_x_mm,
              last.odom_y_mm);
  EXPECT_NEAR(last.odom_x_mm, 1000, 10);
  EXPECT_LE(peak, 1010);
  EXPECT_FALSE(last.moving);
  EXPECT_FALSE(sim.position_controller().moving());
  // The truth agrees with the odometry to within the model's slip.
  EXPECT_NEAR(sim.truth_state().pose.x - sim.start_pose().x, 1.0, 0.03);
}

TEST(PositionCommands, VelDuringAMoveCancelsIt) {
  Simulation sim(open_floor());
  sim.move_distance(2000);
  sim.run_for(1.5);
  EXPECT_TRUE(sim.position_controller().moving());
  sim.set_velocity(0);  // the latest command of the axis wins
  EXPECT_FALSE(sim.position_controller().moving());
  sim.run_for(3);
  const RobotTelemetry t = sim.take_telemetry();
  EXPECT_FALSE(t.moving);
  EXPECT_LT(t.odom_x_mm, 1000);  // stopped far short of the 2 m
}

TEST(PositionCommands, RvelCancelsAHeadingAndVelKeepsIt) {
  Simulation sim(open_floor());
  sim.set_heading(90);
  sim.set_velocity(200);  // the other axis: driving while turning to the heading
  sim.run_for(4);
  EXPECT_TRUE(sim.position_controller().heading_goal_rad());
  const RobotTelemetry t = sim.take_telemetry();
  EXPECT_NEAR(t.odom_theta_rad * kDeg, 90, 1.5);
  EXPECT_GT(t.odom_y_mm, 300);  // it drove along the new heading
  sim.set_rotational_velocity(0);
  EXPECT_FALSE(sim.position_controller().heading_goal_rad());
  sim.stop();
  sim.run_for(2);
  EXPECT_FALSE(sim.take_telemetry().moving);
}

}  // namespace
}  // namespace pmesh::sim
