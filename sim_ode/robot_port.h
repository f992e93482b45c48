// RobotPort: what the simulator's ARCOS server needs from the simulated robot. The server
// decodes commands and calls these; the simulator's robot model implements them in robot units,
// as a Pioneer's microcontroller would, with its own acceleration and speed limits.
#pragma once

#include <cstdint>
#include <vector>

namespace pmesh::sim {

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
  bool moving = false;  // any wheel turning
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
  virtual void stop() = 0;  // STOP, CLOSE and the watchdog: decelerate to a halt

  // The state for the next SIP; drains the list of sonars fired.
  virtual RobotTelemetry take_telemetry() = 0;
};

}  // namespace pmesh::sim
