// RobotEmulator: a robot microcontroller for the bridge's integration tests before (or besides)
// pioneer-sim: the simulator's own ArcosServer, polled in real time on a thread, over a kinematic
// fake robot whose wheels take the commanded speeds at once and whose sonars read fixed ranges
// (sonars 3 and 4 see a wall 1 m ahead unless told otherwise). What the robot was told is kept in
// atomics the test reads.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "sim_ode/arcos_server/arcos_server.h"

namespace pmesh::sip_bridge::testing {

class KinematicRobot : public sim::RobotPort {
 public:
  std::atomic<double> left_mm_s{0}, right_mm_s{0};
  std::atomic<bool> motors{false}, sonar{false};
  std::atomic<int> vel2_commands{0}, stops{0};
  std::array<double, 8> ranges_mm = {5000, 5000, 5000, 1000, 1000, 5000, 5000, 5000};

  void enable_motors(bool on) override { motors = on; }
  void enable_sonar(bool on) override { sonar = on; }
  void reset_odometry() override { x_ = y_ = th_ = 0; }
  void set_velocity(double mm_s) override { left_mm_s = right_mm_s = mm_s; }
  void set_rotational_velocity(double) override {}
  void set_wheel_velocities(double l, double r) override {
    ++vel2_commands;
    if (!motors) return;
    left_mm_s = l;
    right_mm_s = r;
  }
  void set_translational_accel(double) override {}
  void set_max_velocity(double) override {}
  void set_max_rotational_velocity(double) override {}
  void set_rotational_accel(double) override {}
  // Position commands: the bridge never sends them, so this robot ignores them.
  void set_heading(double) override {}
  void turn_by(double) override {}
  void move_distance(double) override {}
  void stop() override {
    ++stops;
    left_mm_s = right_mm_s = 0;
  }
  void emergency_stop() override { stop(); }
  sim::MotionSettings motion_settings() const override { return {}; }

  sim::RobotTelemetry take_telemetry() override {
    const auto now = std::chrono::steady_clock::now();
    const double dt = last_ == std::chrono::steady_clock::time_point{}
                          ? 0
                          : std::chrono::duration<double>(now - last_).count();
    last_ = now;
    const double l = left_mm_s, r = right_mm_s;
    const double v = (l + r) / 2, w = (r - l) / 500.0;  // 0.5 m track
    x_ += v * std::cos(th_) * dt;
    y_ += v * std::sin(th_) * dt;
    th_ += w * dt;
    sim::RobotTelemetry t;
    t.odom_x_mm = x_;
    t.odom_y_mm = y_;
    t.odom_theta_rad = th_;
    t.left_mm_s = l;
    t.right_mm_s = r;
    t.motors_enabled = motors;
    t.sonar_enabled = sonar;
    t.moving = l != 0 || r != 0;
    if (sonar) {
      for (uint8_t i = 0; i < 8; ++i)
        t.sonars_fired.push_back({i, ranges_mm[i]});
    }
    return t;
  }

 private:
  std::chrono::steady_clock::time_point last_{};
  double x_ = 0, y_ = 0, th_ = 0;
};

class RobotEmulator {
 public:
  explicit RobotEmulator(sim::ArcosServerConfig config = {}) {
    if (config.port == 8101) config.port = 0;  // tests never take the well-known port
    server_ = std::make_unique<sim::ArcosServer>(config, robot_);
    port_ = server_->port();
    pty_ = server_->pty_path();
    thread_ = std::thread([this] {
      const auto start = std::chrono::steady_clock::now();
      while (!stop_) {
        {
          std::lock_guard lock(mutex_);
          server_->poll(std::chrono::steady_clock::now() - start);
          open_ = server_->client_open();
          connections_ = server_->stats().connections;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  ~RobotEmulator() {
    stop_ = true;
    thread_.join();
  }

  KinematicRobot& robot() { return robot_; }
  uint16_t port() const { return port_; }
  const std::string& pty_path() const { return pty_; }
  bool client_open() const { return open_; }
  uint64_t connections() const { return connections_; }

 private:
  KinematicRobot robot_;
  std::unique_ptr<sim::ArcosServer> server_;
  uint16_t port_ = 0;
  std::string pty_;
  std::mutex mutex_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> open_{false};
  std::atomic<uint64_t> connections_{0};
  std::thread thread_;
};

}  // namespace pmesh::sip_bridge::testing
