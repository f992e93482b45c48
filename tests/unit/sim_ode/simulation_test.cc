// The simulated robot through RobotPort, as the ARCOS server drives it: no TCP, no DDS, and
// simulated time as fast as the machine runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "sim_ode/simulation.h"
#include "sim_ode/world_loader.h"

namespace pmesh::sim {
namespace {

constexpr double kPi = std::numbers::pi;

WorldSpec open_floor() {
  WorldSpec w;
  w.name = "open";
  return w;
}

double heading_change(double from, double to) {
  return std::remainder(to - from, 2 * kPi);
}

TEST(Simulation, Vel300SettlesAfterAnAccelerationRamp) {
  Simulation sim(open_floor());
  sim.set_velocity(300);
  // Half a second in, the ramp (300 mm/s^2) has the robot at about 150 mm/s, not at 300.
  sim.run_for(0.5);
  const double v_half = sim.truth_state().forward_speed;
  EXPECT_NEAR(v_half, 0.15, 0.03);
  sim.run_for(1.5);
  const Pose2D p0 = sim.truth_state().pose;
  const RobotTelemetry t0 = sim.take_telemetry();
  sim.run_for(3.0);
  const TruthState s = sim.truth_state();
  const RobotTelemetry t1 = sim.take_telemetry();
  EXPECT_NEAR(s.forward_speed, 0.300, 0.015);
  const double true_dist = std::hypot(s.pose.x - p0.x, s.pose.y - p0.y);
  EXPECT_NEAR(true_dist / 3.0, 0.300, 0.015);
  EXPECT_NEAR(t1.left_mm_s, 300, 15);
  EXPECT_NEAR(t1.right_mm_s, 300, 15);
  const double odom_dist =
      std::hypot(t1.odom_x_mm - t0.odom_x_mm, t1.odom_y_mm - t0.odom_y_mm) / 1000;
  EXPECT_NEAR(odom_dist, true_dist, 0.03 * true_dist);
  // Whole run: odometry from the origin against the true displacement from the start.
  const Pose2D start = sim.start_pose();
  const double true_total = std::hypot(s.pose.x - start.x, s.pose.y - start.y);
  EXPECT_NEAR(std::hypot(t1.odom_x_mm, t1.odom_y_mm) / 1000, true_total, 0.03 * true_total);
  EXPECT_NEAR(s.pose.y, start.y, 0.05);  // straight
  std::printf("v(0.5 s)=%.3f m/s, v=%.4f m/s, true %.3f m odom %.3f m\n", v_half, s.forward_speed,
              true_dist, odom_dist);
}

TEST(Simulation, Vel2FasterRightWheelTurnsLeft) {
  Simulation sim(open_floor());
  sim.set_wheel_velocities(200, 400);
  sim.run_for(4.0);
  const TruthState s = sim.truth_state();
  EXPECT_GT(heading_change(sim.start_pose().theta, s.pose.theta), 0.3);  // counter-clockwise
  EXPECT_GT(s.pose.y, sim.start_pose().y + 0.1);                         // and towards +y (left)
  const RobotTelemetry t = sim.take_telemetry();
  EXPECT_GT(t.odom_theta_rad, 0.3);
  std::printf("VEL2 200/400: true dtheta=%.3f odom=%.3f\n",
              heading_change(sim.start_pose().theta, s.pose.theta), t.odom_theta_rad);
}

TEST(Simulation, Vel2FasterLeftWheelTurnsRight) {
  Simulation sim(open_floor());
  sim.set_wheel_velocities(400, 200);
  sim.run_for(4.0);
  const TruthState s = sim.truth_state();
  EXPECT_LT(heading_change(sim.start_pose().theta, s.pose.theta), -0.3);
  EXPECT_LT(s.pose.y, sim.start_pose().y - 0.1);
}

TEST(Simulation, RvelTurnsInPlace) {
  Simulation sim(open_floor());
  sim.set_rotational_velocity(45);
  sim.run_for(1.5);  // ramp up at 100 deg/s^2 takes 0.45 s
  const double yaw_rate = sim.truth_state().yaw_rate * 180 / kPi;
  const Pose2D a = sim.truth_state().pose;
  const RobotTelemetry ta = sim.take_telemetry();
  sim.run_for(3.0);
  const Pose2D b = sim.truth_state().pose;
  const RobotTelemetry tb = sim.take_telemetry();
  const double true_turn = heading_change(a.theta, b.theta);  // 135 deg in 3 s, counter-clockwise
  EXPECT_NEAR(yaw_rate, 45, 45 * 0.1);
  EXPECT_NEAR(true_turn, 0.75 * kPi, 0.1 * 0.75 * kPi);
  // In place: the centre stays put, and the wheels turn in opposite directions.
  const Pose2D start = sim.start_pose();
  EXPECT_LT(std::hypot(b.x - start.x, b.y - start.y), 0.05);
  EXPECT_LT(tb.left_mm_s, -30);
  EXPECT_GT(tb.right_mm_s, 30);
  const double odom_turn = heading_change(ta.odom_theta_rad, tb.odom_theta_rad);
  EXPECT_NEAR(odom_turn, true_turn, 0.05 * std::abs(true_turn));
  std::printf(
      "RVEL 45: yaw rate %.2f deg/s, true turn %.1f deg, odom turn %.1f deg, drift %.3f m\n",
      yaw_rate, true_turn * 180 / kPi, odom_turn * 180 / kPi,
      std::hypot(b.x - start.x, b.y - start.y));
}

// Side walls with inner faces at y = +-0.8 m and, optionally, a box whose near face is `ahead`
// metres in front of the forward sonars (x = 0.245 m on the robot).
WorldSpec walled_lane(std::optional<double> ahead) {
  WorldSpec w;
  w.name = "lane";
  w.boxes.push_back({"left_wall", 2.0, 0.85, 8.0, 0.1, 0.6, 0, true});
  w.boxes.push_back({"right_wall", 2.0, -0.85, 8.0, 0.1, 0.6, 0, true});
  if (ahead) w.boxes.push_back({"target", 0.245 + *ahead + 0.25, 0.0, 0.5, 1.0, 0.6, 0, false});
  return w;
}

TEST(Simulation, BoxOneMetreAheadReadsOneMetreOnTheForwardSonars) {
  Simulation sim(walled_lane(1.0));
  sim.run_for(0.35);  // each ring fires its eight in 320 ms
  const RobotTelemetry t = sim.take_telemetry();
  ASSERT_GE(t.sonars_fired.size(), 16u);
  std::array<double, 16> range{};
  for (const auto& f : t.sonars_fired)
    range[f.index] = f.range_mm / 1000;
  EXPECT_NEAR(range[3], 1.0, 0.05);
  EXPECT_NEAR(range[4], 1.0, 0.05);
  // The side sonars see the walls, 0.8 m from the centre line, minus their own offset (0.136 m).
  EXPECT_NEAR(range[0], 0.8 - 0.136, 0.05 * 0.664);
  EXPECT_NEAR(range[7], 0.8 - 0.136, 0.05 * 0.664);
  std::printf("sonar: ");
  for (double r : range)
    std::printf("%.3f ", r);
  std::printf("\n");
}

TEST(Simulation, RearSonarsReadAWallBehindTheRobot) {
  WorldSpec w = walled_lane(std::nullopt);
  // A wall across the lane whose face is 1.2 m behind the rear sonars (x = -0.241 m).
  w.boxes.push_back({"behind", -0.241 - 1.2 - 0.25, 0.0, 0.5, 1.6, 0.6, 0, false});
  SimConfig config;
  config.sonar.noise_stddev_m = 0;
  Simulation sim(w, config);
  sim.run_for(0.35);
  std::array<double, 16> range{};
  for (const auto& f : sim.take_telemetry().sonars_fired)
    range[f.index] = f.range_mm / 1000;
  std::printf("rear sonars: ");
  for (int i = 8; i < 16; ++i)
    std::printf("%.3f ", range[i]);
  std::printf("\n");
  EXPECT_NEAR(range[11], 1.2, 0.02);  // -170 and 170 degrees: the cone's axis-near ray is square
  EXPECT_NEAR(range[12], 1.2, 0.02);
  EXPECT_NEAR(range[8], 0.8 - 0.136, 0.03);  // the side ones see the lane's walls
  EXPECT_NEAR(range[15], 0.8 - 0.136, 0.03);
  // The front ring has nothing ahead: its forward pair only catches the lane's walls with the
  // cone's outer rays, 25 degrees off the lane, at about 1.83 m.
  EXPECT_NEAR(range[3], 0.773 / std::sin(25 * kPi / 180), 0.03);
  EXPECT_NEAR(range[4], 0.773 / std::sin(25 * kPi / 180), 0.03);
}

TEST(Simulation, SonarNoiseHasTheConfiguredSpread) {
  SimConfig config;
  config.sonar.noise_stddev_m = 0.03;
  Simulation sim(walled_lane(1.0), config);
  std::vector<double> r;
  for (int i = 0; i < 200; ++i) {  // sonar 3 fires once every 320 ms
    sim.run_for(0.32);
    for (const auto& f : sim.take_telemetry().sonars_fired) {
      if (f.index == 3) r.push_back(f.range_mm / 1000);
    }
  }
  ASSERT_GE(r.size(), 190u);
  double mean = 0, var = 0;
  for (double x : r)
    mean += x / r.size();
  for (double x : r)
    var += (x - mean) * (x - mean) / (r.size() - 1);
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(std::sqrt(var), 0.03, 0.008);
}

TEST(Simulation, SonarFiresInSequenceAndReportsMaxRangeWithoutEcho) {
  Simulation sim(open_floor());
  sim.run_for(0.1);
  const RobotTelemetry first = sim.take_telemetry();
  // A 40 ms cycle, both rings at once: by 100 ms (fires at 0, 40, 80 ms) sonars 0, 8, 1, 9, 2, 10.
  ASSERT_EQ(first.sonars_fired.size(), 6u);
  for (size_t i = 0; i < first.sonars_fired.size(); ++i) {
    EXPECT_EQ(first.sonars_fired[i].index, i / 2 + (i % 2) * 8) << i;
    EXPECT_DOUBLE_EQ(first.sonars_fired[i].range_mm, 5000);
  }
  EXPECT_TRUE(sim.take_telemetry().sonars_fired.empty());  // drained
  sim.enable_sonar(false);
  sim.run_for(0.5);
  EXPECT_TRUE(sim.take_telemetry().sonars_fired.empty());
  EXPECT_FALSE(sim.take_telemetry().sonar_enabled);
}

TEST(Simulation, CollisionIsDetectedAndCountedOncePerEpisode) {
  Simulation sim(walled_lane(0.8));
  EXPECT_EQ(sim.truth_state().collisions, 0u);
  // Nearest are the side walls: 0.8 m from the centre line, the footprint 0.2485 m to each side.
  EXPECT_NEAR(sim.truth_state().clearance, 0.8 - 0.2485, 0.005);
  sim.set_velocity(400);
  sim.run_for(5.0);  // reaches the box after about 2.5 s and keeps pushing
  TruthState s = sim.truth_state();
  EXPECT_EQ(s.collisions, 1u);
  EXPECT_TRUE(s.in_contact);
  EXPECT_LT(s.clearance, 0.01);
  ASSERT_EQ(sim.truth().collisions().size(), 1u);
  EXPECT_EQ(sim.truth().collisions()[0].obstacle, "target");
  const RobotTelemetry pushing = sim.take_telemetry();
  std::printf("pushing: wheels %.1f %.1f mm/s\n", pushing.left_mm_s, pushing.right_mm_s);
  EXPECT_TRUE(pushing.left_stalled && pushing.right_stalled);
  // Back off, then drive in again: a second episode.
  sim.set_velocity(-300);
  sim.run_for(3.5);
  EXPECT_FALSE(sim.truth_state().in_contact);
  EXPECT_GT(sim.truth_state().clearance, 0.1);
  sim.set_velocity(400);
  sim.run_for(4.0);
  EXPECT_EQ(sim.truth_state().collisions, 2u);
}

std::vector<Pose2D> scripted_run(uint64_t seed, std::vector<double>* sonar_mm) {
  SimConfig config;
  config.seed = seed;
  config.sonar.noise_stddev_m = 0.02;
  Simulation sim(load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml"), config);
  std::vector<Pose2D> poses;
  for (int i = 0; i < 6; ++i) {
    sim.set_velocity(350);
    sim.set_rotational_velocity(i % 2 ? 15 : -15);
    sim.run_for(0.5);
    poses.push_back(sim.truth_state().pose);
    for (const auto& f : sim.take_telemetry().sonars_fired)
      sonar_mm->push_back(f.range_mm);
  }
  return poses;
}

TEST(Simulation, SameSeedAndCommandsGiveTheSameTrajectory) {
  std::vector<double> sonar_a, sonar_b, sonar_c;
  const auto a = scripted_run(7, &sonar_a);
  const auto b = scripted_run(7, &sonar_b);
  const auto c = scripted_run(8, &sonar_c);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
  }
  EXPECT_EQ(sonar_a, sonar_b);
  EXPECT_NE(sonar_a, sonar_c);  // the seed drives the sonar noise
  EXPECT_GT(a.back().x, a.front().x + 0.5);
}

TEST(Simulation, DisabledMotorsDoNotMoveAndStopRampsDown) {
  Simulation sim(open_floor());
  sim.enable_motors(false);
  sim.set_velocity(300);
  sim.run_for(1.0);
  EXPECT_LT(std::abs(sim.truth_state().forward_speed), 0.005);
  EXPECT_FALSE(sim.take_telemetry().motors_enabled);
  sim.enable_motors(true);
  sim.set_velocity(300);
  sim.run_for(2.0);
  EXPECT_NEAR(sim.truth_state().forward_speed, 0.3, 0.015);
  sim.stop();
  sim.run_for(0.5);  // decelerating at 300 mm/s^2: about 150 mm/s left
  EXPECT_NEAR(sim.truth_state().forward_speed, 0.15, 0.03);
  sim.run_for(1.0);
  EXPECT_LT(std::abs(sim.truth_state().forward_speed), 0.01);
}

TEST(Simulation, AStandingRobotStaysPut) {
  Simulation sim(open_floor());
  sim.run_for(30.0);
  const TruthState s = sim.truth_state();
  EXPECT_LT(std::hypot(s.pose.x - sim.start_pose().x, s.pose.y - sim.start_pose().y), 0.001);
  const RobotTelemetry t = sim.take_telemetry();
  EXPECT_LT(std::hypot(t.odom_x_mm, t.odom_y_mm), 1.0);
  EXPECT_FALSE(t.moving);
}

TEST(Simulation, StartPoseComesFromTheWorldUnlessOverridden) {
  const WorldSpec corridor = load_world_file(PMESH_SOURCE_DIR "/sim_ode/worlds/corridor.yaml");
  EXPECT_NEAR(Simulation(corridor).truth_state().pose.x, corridor.start.x, 1e-6);
  SimConfig config;
  config.start_pose = Pose2D{2.0, -0.5, kPi / 2};
  Simulation sim(corridor, config);
  EXPECT_NEAR(sim.truth_state().pose.x, 2.0, 1e-6);
  EXPECT_NEAR(sim.truth_state().pose.theta, kPi / 2, 1e-6);
  sim.set_velocity(300);
  sim.run_for(2.0);
  EXPECT_GT(sim.truth_state().pose.y, -0.5 + 0.2);  // facing +y, it drives that way
  EXPECT_NEAR(sim.truth_state().pose.x, 2.0, 0.02);
}

TEST(Simulation, SetoResetsTheOdometryNotTheTruth) {
  Simulation sim(open_floor());
  sim.set_velocity(300);
  sim.run_for(2.0);
  EXPECT_GT(sim.take_telemetry().odom_x_mm, 200);
  const double x = sim.truth_state().pose.x;
  sim.reset_odometry();
  const RobotTelemetry t = sim.take_telemetry();
  EXPECT_EQ(t.odom_x_mm, 0);
  EXPECT_EQ(t.odom_y_mm, 0);
  EXPECT_EQ(sim.truth_state().pose.x, x);
}

// --true-odometry: through a slipping turn and a SETO the SIP pose is the truth's, in the
// odometry's frame; without it the same run drifts (the check that the diagnostic changes
// something).
TEST(Simulation, TrueOdometryIsTheTruePoseFromTheLastSeto) {
  SimConfig config;
  config.true_odometry = true;
  Simulation sim(open_floor(), config);
  Simulation wheels(open_floor());
  for (Simulation* s : {&sim, &wheels}) {
    s->set_wheel_velocities(100, 400);
    s->run_for(3.0);
  }
  const auto odometry_error = [](Simulation& s, const Pose2D& origin) {
    const RobotTelemetry t = s.take_telemetry();
    const Pose2D p = s.truth_state().pose;
    const double c = std::cos(origin.theta), si = std::sin(origin.theta);
    const double dx = p.x - origin.x, dy = p.y - origin.y;
    return std::hypot(t.odom_x_mm / 1000 - (c * dx + si * dy),
                      t.odom_y_mm / 1000 - (-si * dx + c * dy)) +
           std::abs(heading_change(p.theta - origin.theta, t.odom_theta_rad));
  };
  EXPECT_LT(odometry_error(sim, sim.start_pose()), 1e-6);
  EXPECT_GT(odometry_error(wheels, wheels.start_pose()), 1e-3);

  sim.reset_odometry();
  const Pose2D origin = sim.truth_state().pose;
  sim.set_wheel_velocities(300, -100);
  sim.run_for(2.0);
  EXPECT_LT(odometry_error(sim, origin), 1e-6);
  EXPECT_GT(sim.odometry().distance_mm(), 500);
}

}  // namespace
}  // namespace pmesh::sim
