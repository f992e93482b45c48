// FakeMesh: publishes one robot's topics with known values at 10 Hz (heartbeat at 1 Hz) from a
// thread of the test, standing in for the services, so a test can check that the dashboard shows
// exactly these numbers.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "idl/runtime/reader.h"
#include "idl/runtime/writer.h"
#include "tests/support/test_environment.h"

namespace pmesh::testing {

struct KnownValues {
  std::array<float, 8> sonar{0.42f, 0.91f, 1.33f, 1.57f, 2.26f, 3.08f, 0.77f, 0.28f};
  double x_m = 1.23;
  double y_m = -0.45;
  float measured_left = 0.21f;
  float measured_right = 0.35f;
  float commanded_left = 0.25f;
  float commanded_right = 0.30f;
  float stereo_front = 1.87f;
  float left_front = 0.84f;
  float right_front = 1.62f;
  float front = 2.37f;
};

class FakeMesh {
 public:
  explicit FakeMesh(const std::string& robot, KnownValues values = {})
      : values_(values),
        participant_(test_participant_config(robot)),
        sonar_(participant_),
        stereo_(participant_),
        trace_(participant_),
        command_(participant_),
        state_(participant_),
        status_(participant_) {
    thread_ = std::thread([this] { run(); });
  }
  ~FakeMesh() {
    stop_ = true;
    thread_.join();
  }

  const KnownValues& values() const { return values_; }
  // Stops publishing; the writers stay, so transient-local topics keep their last sample.
  void fall_silent() { silent_ = true; }

 private:
  void run() {
    using namespace std::chrono_literals;
    int tick = 0;
    while (!stop_) {
      if (silent_) {
        std::this_thread::sleep_for(20ms);
        continue;
      }
      publish_sensors();
      if (tick++ % 10 == 0) publish_status();
      std::this_thread::sleep_for(100ms);
    }
  }

  void publish_sensors() {
    std::vector<pmesh_SonarReading> readings;
    for (int i = 0; i < 8; ++i) {
      pmesh_SonarReading r{};
      r.index = static_cast<uint8_t>(i);
      r.range_m = values_.sonar[static_cast<std::size_t>(i)];
      r.echo = true;
      readings.push_back(r);
    }
    pmesh_SonarScan scan{};
    scan.min_range_m = 0.1f;
    scan.max_range_m = 5.0f;
    borrow_into(scan.readings, std::span(readings));
    sonar_.write(scan);

    pmesh_StereoObstacle obstacle{};
    obstacle.obstacle = true;
    obstacle.front_distance_m = values_.stereo_front;
    obstacle.contour_points = 300;
    obstacle.matched_points = 120;
    stereo_.write(obstacle);

    pmesh_ControllerTrace trace{};
    trace.left_front_m = values_.left_front;
    trace.right_front_m = values_.right_front;
    trace.front_m = values_.front;
    trace.left_front_source = pmesh_SOURCE_SONAR;
    trace.right_front_source = pmesh_SOURCE_SONAR;
    trace.front_source = pmesh_SOURCE_STEREO;
    trace.left_mps = values_.commanded_left;
    trace.right_mps = values_.commanded_right;
    trace.mode = pmesh_MODE_DEGRADED;
    set_text(trace.reason, "test reason");
    trace_.write(trace);

    pmesh_WheelCommand command{};
    command.left_mps = values_.commanded_left;
    command.right_mps = values_.commanded_right;
    set_text(command.source, "fake-mesh");
    command_.write(command);

    pmesh_RobotState state{};
    state.link = pmesh_LINK_CONNECTED;
    state.x_m = values_.x_m;
    state.y_m = values_.y_m;
    state.v_left_mps = values_.measured_left;
    state.v_right_mps = values_.measured_right;
    state.battery_v = 12.5f;
    state_.write(state);
  }

  void publish_status() {
    pmesh_ServiceStatus status{};
    set_text(status.service, "fake-service");
    status.state = pmesh_SERVICE_RUNNING;
    status_.write(status);
  }

  KnownValues values_;
  Participant participant_;
  Writer<pmesh_SonarScan> sonar_;
  Writer<pmesh_StereoObstacle> stereo_;
  Writer<pmesh_ControllerTrace> trace_;
  Writer<pmesh_WheelCommand> command_;
  Writer<pmesh_RobotState> state_;
  Writer<pmesh_ServiceStatus> status_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> silent_{false};
  std::thread thread_;
};

}  // namespace pmesh::testing
