// RobotPort: what the simulator's ARCOS server needs from the simulated robot. The server
// decodes commands and calls these; the simulator's robot model implements them in robot units,
// as a Pioneer's microcontroller would, with its own acceleration and speed limits.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace pmesh::sim {

// The motion limits in force and their ceilings, robot units, for the configuration packet.
struct MotionSettings {
  double trans_vel_max = 0, trans_accel = 0, trans_decel = 0;  // mm/s, mm/s^2 (SETV, SETA)
  double rot_vel_max = 0, rot_accel = 0, rot_decel = 0;        // deg/s, deg/s^2 (SETRV, SETRA)
  double trans_vel_top = 0, rot_vel_top = 0;                   // what SETV/SETRV are capped at
};

// Everything one SIP reports, in robot units (mm, mm/s, radians for heading), computed from the
// simulated wheels (odometry drifts like a real robot's) and the sonar model.
struct RobotTelemetry {
  double odom_x_mm = 0;  // integrated from wheel rotation, since the last reset
  double odom_y_mm = 0;
  double odom_theta_rad = 0;
  double left_mm_s = 0;  // measured wheel speeds
  double right_mm_s = 0;
  double rot_vel_deg_s = 0;
  double battery_v = 12.5;
  bool left_stalled = false;
  bool right_stalled = false;
  bool motors_enabled = false;
  bool sonar_enabled = false;
  bool moving = false;                     // any wheel turning
  std::optional<double> heading_goal_rad;  // a HEAD/DHEAD goal being held (the SIP's control)
  // Bump rings: bit i set when segment i (0..4, from the robot's left to its right) touched an
  // obstacle since the previous take_telemetry().
  uint8_t front_bumpers = 0;
  uint8_t rear_bumpers = 0;
  struct SonarFire {
    uint8_t index;
    double range_mm;  // the maximum range when nothing echoed
  };
  std::vector<SonarFire> sonars_fired;  // since the previous take_telemetry()
};

class RobotPort {
 public:
  virtual ~RobotPort() = default;

  virtual void enable_motors(bool on) = 0;                 // ENABLE
  virtual void enable_sonar(bool on) = 0;                  // SONAR
  virtual void reset_odometry() = 0;                       // SETO
  virtual void set_velocity(double mm_s) = 0;              // VEL (keeps the rotation)
  virtual void set_rotational_velocity(double deg_s) = 0;  // RVEL (keeps the translation)
  virtual void set_wheel_velocities(double left_mm_s, double right_mm_s) = 0;  // VEL2
  virtual void set_translational_accel(double mm_s2) = 0;      // SETA (>0 accel, <0 decel)
  virtual void set_max_velocity(double mm_s) = 0;              // SETV
  virtual void set_max_rotational_velocity(double deg_s) = 0;  // SETRV
  virtual void set_rotational_accel(double deg_s2) = 0;        // SETRA
  // Position commands; a velocity command of the same axis (VEL for MOVE, RVEL for HEAD/DHEAD,
  // VEL2 and STOP for both) cancels them, and they cancel it: the latest command wins.
  virtual void set_heading(double deg) = 0;   // HEAD: absolute, odometry frame, CCW positive
  virtual void turn_by(double deg) = 0;       // DHEAD: from the current heading
  virtual void move_distance(double mm) = 0;  // MOVE: translate this far, then stop
  virtual void stop() = 0;                    // STOP, CLOSE and the watchdog: decelerate to a halt
  virtual void emergency_stop() = 0;          // ESTOP: halt now, not subject to the deceleration

  virtual MotionSettings motion_settings() const = 0;  // for the CONFIG reply

  // The state for the next SIP; drains the list of sonars fired.
  virtual RobotTelemetry take_telemetry() = 0;
};

}  // namespace pmesh::sim
