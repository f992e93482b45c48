// A RobotPort that records what the server asked of it and reports telemetry set by the test.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim_ode/robot_port.h"

namespace pmesh::sim::testing {

class FakeRobotPort : public RobotPort {
 public:
  void enable_motors(bool on) override {
    log("enable", on);
    motors = on;
  }
  void enable_sonar(bool on) override {
    log("sonar", on);
    sonar = on;
  }
  void reset_odometry() override {
    log("seto", 0);
    ++odometry_resets;
  }
  void set_velocity(double v) override {
    log("vel", v);
    vel = v;
  }
  void set_rotational_velocity(double v) override {
    log("rvel", v);
    rvel = v;
  }
  void set_wheel_velocities(double l, double r) override {
    log("vel2", l);
    left = l;
    right = r;
  }
  void set_translational_accel(double a) override {
    log("seta", a);
    trans_accel.push_back(a);
  }
  void set_max_velocity(double v) override {
    log("setv", v);
    max_vel = v;
  }
  void set_max_rotational_velocity(double v) override {
    log("setrv", v);
    max_rvel = v;
  }
  void set_rotational_accel(double a) override {
    log("setra", a);
    rot_accel = a;
  }
  void set_heading(double deg) override {
    log("head", deg);
    heading = deg;
  }
  void turn_by(double deg) override {
    log("dhead", deg);
    turn = deg;
  }
  void move_distance(double mm) override {
    log("move", mm);
    move = mm;
  }
  MotionSettings motion_settings() const override { return settings; }
  void emergency_stop() override { log("estop", 0); }
  void stop() override {
    log("stop", 0);
    ++stops;
  }
  RobotTelemetry take_telemetry() override {
    ++telemetry_taken;
    RobotTelemetry t = telemetry;
    telemetry.sonars_fired.clear();
    return t;
  }

  struct Call {
    std::string what;
    double value;
  };
  std::vector<Call> calls;
  bool has(const std::string& what) const {
    for (const Call& c : calls) {
      if (c.what == what) return true;
    }
    return false;
  }

  bool motors = false, sonar = false;
  int odometry_resets = 0, stops = 0, telemetry_taken = 0;
  std::optional<double> vel, rvel, left, right, max_vel, max_rvel, rot_accel, heading, turn, move;
  MotionSettings settings{700, 300, 250, 100, 100, 90, 1200, 300};
  std::vector<double> trans_accel;
  RobotTelemetry telemetry;

 private:
  void log(const std::string& what, double v) { calls.push_back({what, v}); }
};

}  // namespace pmesh::sim::testing
