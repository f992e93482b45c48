// The optional rate gyro: its error model, and the simulated robot's odometry taking its heading
// from it (ARCOS gyro type 2).
#include "sim_ode/rate_gyro.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim_ode/simulation.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180;

// The heading the gyro integrates over `seconds` of turning at `rate` rad/s, in 2 ms steps.
double integrated(RateGyro& gyro, double rate, double seconds) {
  double heading = 0;
  const double dt = 0.002;
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i)
    heading += gyro.measure(rate, dt) * dt;
  return heading;
}

TEST(RateGyro, AnErrorFreeGyroReadsTheTrueRate) {
  RateGyro gyro({0, 0, 0, 1});
  EXPECT_DOUBLE_EQ(gyro.measure(0.7, 0.002), 0.7);
  EXPECT_NEAR(integrated(gyro, 0.5, 10), 5.0, 1e-9);
}

TEST(RateGyro, BiasAndScaleErrorAddUp) {
  RateGyro gyro({0.01, 0, 0.003, 1});
  // 100 s at 0.1 rad/s: 10 rad read 0.3 % high, plus 0.01 deg/s for 100 s.
  EXPECT_NEAR(integrated(gyro, 0.1, 100), 10 * 1.003 + 1.0 * kRadPerDeg, 1e-6);
}

TEST(RateGyro, NoiseIsARandomWalkGrowingWithTheRootOfTime) {
  // 400 gyros standing still for 25 s: the headings' spread is N sqrt(t) = 0.5 deg.
  std::vector<double> h;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    RateGyro gyro({0, 0.1, 0, seed});
    h.push_back(integrated(gyro, 0, 25));
  }
  double mean = 0, var = 0;
  for (double x : h)
    mean += x / h.size();
  for (double x : h)
    var += (x - mean) * (x - mean) / (h.size() - 1);
  // The sample deviation of 400 normal draws is within 10 % of the true one (>4 sigma).
  EXPECT_NEAR(std::sqrt(var) / kRadPerDeg, 0.5, 0.05);
  EXPECT_NEAR(mean / kRadPerDeg, 0, 0.1);
}

TEST(RateGyro, TheSameSeedGivesTheSameReadings) {
  RateGyro a({0.01, 0.1, 0.003, 7}), b({0.01, 0.1, 0.003, 7}), c({0.01, 0.1, 0.003, 8});
  const double ha = integrated(a, 0.3, 5), hb = integrated(b, 0.3, 5), hc = integrated(c, 0.3, 5);
  EXPECT_DOUBLE_EQ(ha, hb);
  EXPECT_NE(ha, hc);
}

// A walker brushing the robot's front corner while it stands: the push turns the body, and the
// wheels, which do not roll, see none of it. The gyro does.
WorldSpec brushed() {
  return parse_world(R"(
start: {x: 0, y: 0}
movers:
  - {name: person, radius: 0.25, speed: 0.5, path: [[0.3, 2], [0.3, -2]]}
)",
                     "brushed.yaml");
}

double heading_error(Simulation& sim) {
  const RobotTelemetry t = sim.take_telemetry();
  const double truth = sim.truth_state().pose.theta - sim.start_pose().theta;
  return std::abs(std::remainder(t.odom_theta_rad - truth, 2 * std::numbers::pi));
}

TEST(SimulationWithGyro, APushTurnsTheOdometryHeadingWithTheBody) {
  SimConfig with_gyro;
  with_gyro.gyro = RateGyroConfig{0, 0, 0, 1};
  Simulation gyro_sim(brushed(), with_gyro);
  Simulation wheel_sim(brushed());
  gyro_sim.run_for(8);
  wheel_sim.run_for(8);
  const double turned = std::abs(gyro_sim.truth_state().pose.theta);
  ASSERT_GT(turned, 0.1) << "the push did not turn the robot: the test proves nothing";
  EXPECT_LT(heading_error(gyro_sim), 0.01);
  EXPECT_GT(heading_error(wheel_sim), 0.5 * std::abs(wheel_sim.truth_state().pose.theta));
  std::printf("pushed: turned %.3f rad; heading error with the gyro %.4f rad, wheels alone %.3f\n",
              turned, heading_error(gyro_sim), heading_error(wheel_sim));
}

TEST(SimulationWithGyro, DrivingArcsTheHeadingFollowsTheBody) {
  SimConfig with_gyro;
  with_gyro.gyro = RateGyroConfig{0, 0, 0, 1};
  Simulation sim(WorldSpec{}, with_gyro);
  EXPECT_TRUE(sim.has_gyro());
  for (int i = 0; i < 4; ++i) {
    sim.set_wheel_velocities(i % 2 ? 150 : 350, i % 2 ? 350 : 150);
    sim.run_for(4);
  }
  EXPECT_LT(heading_error(sim), 0.005);
  EXPECT_FALSE(Simulation(WorldSpec{}).has_gyro());
}

}  // namespace
}  // namespace pmesh::sim
