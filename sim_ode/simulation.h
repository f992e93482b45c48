// Simulation: one simulated Pioneer 3-AT in one world, stepped with a fixed physics step on its
// own clock (never the wall clock). It is the robot the ARCOS server talks to: it implements
// RobotPort in robot units, as the Pioneer's microcontroller would (velocity ramps, odometry from
// the wheels, the sonar ring firing in sequence), and it keeps the ground truth that judges a run.
// No DDS and no sockets here: the pioneer-sim program wires it to those.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "sim_ode/bump_rings.h"
#include "sim_ode/odometry.h"
#include "sim_ode/pioneer3at.h"
#include "sim_ode/position_controller.h"
#include "sim_ode/rate_gyro.h"
#include "sim_ode/robot_port.h"
#include "sim_ode/sonar_ring.h"
#include "sim_ode/trajectory_recorder.h"
#include "sim_ode/truth_monitor.h"
#include "sim_ode/velocity_controller.h"
#include "sim_ode/world.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct SimConfig {
  std::chrono::nanoseconds step = std::chrono::milliseconds(2);
  uint64_t seed = 1;                    // sonar noise and ODE's solver ordering
  std::optional<Pose2D> start_pose;     // overrides the world file's
  bool motors_enabled_at_start = true;  // like MobileSim: a client may drive without ENABLE
  // The differential track this skid-steer model turns like (measured on this model, see
  // sim_ode/README.md): the controller and the odometry both use it, as the firmware does.
  double effective_track_m = 0.40;
  // The optional gyro (rate_gyro.h): when set, the odometry's heading comes from it, and the
  // CONFIG reply says gyro type 2. Its seed is derived from `seed`.
  std::optional<RateGyroConfig> gyro;
  // A diagnostic, not a robot: the odometry is the true pose (from the start pose, or from where
  // the last SETO was), so a run shows what a perfect odometry would give. No slip, no drift, and
  // a push by a walker is seen. The gyro, if set, is then unused.
  bool true_odometry = false;
  Pioneer3atParams robot;
  MotionLimits limits;
  SonarConfig sonar;
  TruthConfig truth;
  ContactParams contact;
  double trajectory_period_s = 0.05;
};

// The ground truth at one instant.
struct TruthState {
  double time_s = 0;
  Pose2D pose;
  double vx = 0, vy = 0;     // world frame, m/s
  double forward_speed = 0;  // m/s
  double yaw_rate = 0;       // rad/s
  double clearance = 0;      // metres
  double distance_travelled = 0;
  uint32_t collisions = 0;
  bool in_contact = false;
  // The nearest obstacle ahead in the camera's front region (world file's camera.front_region),
  // forward from the robot's centre; nullopt when nothing is there (front_distance_truth.h).
  std::optional<double> front_distance;
};

class Simulation : public RobotPort {
 public:
  Simulation(const WorldSpec& spec, SimConfig config = {});

  void step();                   // one physics step
  void run_for(double seconds);  // whole steps covering `seconds`
  // Records the trajectory's sample of this instant whatever the sampling period (at the end).
  void record_final_sample();

  std::chrono::nanoseconds sim_time() const { return config_.step * steps_; }
  double sim_seconds() const { return std::chrono::duration<double>(sim_time()).count(); }
  TruthState truth_state() const;

  const World& world() const { return world_; }
  World& world() { return world_; }
  const Pioneer3at& robot() const { return robot_; }
  const TruthMonitor& truth() const { return truth_; }
  const TrajectoryRecorder& trajectory() const { return trajectory_; }
  const Odometry& odometry() const { return odometry_; }
  const SonarRing& sonar() const { return sonar_; }
  const BumpRings& bumpers() const { return bumpers_; }
  const VelocityController& controller() const { return controller_; }
  const WorldSpec& spec() const { return world_.spec(); }
  const Pose2D& start_pose() const { return start_; }
  bool motors_enabled() const { return motors_enabled_; }
  bool has_gyro() const { return gyro_.has_value(); }

  // RobotPort
  void enable_motors(bool on) override;
  void enable_sonar(bool on) override;
  void reset_odometry() override;
  void set_velocity(double mm_s) override;
  void set_rotational_velocity(double deg_s) override;
  void set_wheel_velocities(double left_mm_s, double right_mm_s) override;
  void set_translational_accel(double mm_s2) override;
  void set_max_velocity(double mm_s) override;
  void set_max_rotational_velocity(double deg_s) override;
  void set_rotational_accel(double deg_s2) override;
  void set_heading(double deg) override;
  void turn_by(double deg) override;
  void move_distance(double mm) override;
  void stop() override;
  void emergency_stop() override;
  MotionSettings motion_settings() const override;
  RobotTelemetry take_telemetry() override;

  const PositionController& position_controller() const { return position_; }
  OdometryPose odometry_pose() const;

 private:
  double front_distance_now(const Pose2D& pose) const;  // -1: nothing ahead
  void update_odometry(double dt);

  struct StallDetector {
    double since_s = -1;
    bool stalled = false;
    void update(double target, double measured, double now_s);
  };

  SimConfig config_;
  Pose2D start_;
  World world_;
  Pioneer3at robot_;
  VelocityController controller_;
  PositionController position_;
  Odometry odometry_;        // the robot's own, reset by SETO
  Odometry odometry_world_;  // never reset, from the start pose: for the picture
  std::optional<RateGyro> gyro_;
  Pose2D odometry_origin_;  // --true-odometry: the true pose where the odometry's frame begins
  SonarRing sonar_;
  BumpRings bumpers_;
  TruthMonitor truth_;
  TrajectoryRecorder trajectory_;
  bool motors_enabled_;
  int64_t truth_every_steps_;
  int64_t steps_ = 0;
  WheelTargets targets_;
  double left_measured_ = 0, right_measured_ = 0;  // mm/s
  StallDetector left_stall_, right_stall_;
  double at_rest_s_ = 0;  // how long the robot has stood still with zero targets
};

}  // namespace pmesh::sim
