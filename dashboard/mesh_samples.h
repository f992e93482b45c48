// What the dashboard takes from each topic it follows, as plain C++ values: the sample header
// (robot, seq, stamp) and the fields the model shows. The DDS adapter makes them from the topic
// types (mesh_conversion.h, one function per type); MeshModel and its tests take nothing else.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dashboard/robot_view.h"

namespace pmesh::dashboard {

struct SonarReadingSample {
  int index = 0;
  float range_m = 0;
  bool echo = false;
  float heading_rad = 0;
};

struct SonarScanSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  float min_range_m = 0;
  float max_range_m = 0;
  std::vector<SonarReadingSample> readings;
};

struct StereoObstacleSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  bool obstacle = false;
  float front_distance_m = 0;
  float disparity_px = 0;
  uint32_t contour_points = 0;
  uint32_t matched_points = 0;
  float processing_time_s = 0;
};

struct ControllerTraceSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  float left_front_m = 0;
  float right_front_m = 0;
  float front_m = 0;
  InputSource left_front_source = InputSource::None;
  InputSource right_front_source = InputSource::None;
  InputSource front_source = InputSource::None;
  float fuzzy_left_mps = 0;
  float fuzzy_right_mps = 0;
  float left_mps = 0;
  float right_mps = 0;
  ControllerMode mode = ControllerMode::Stopped;
  std::string reason;
  float inference_time_s = 0;
};

struct WheelCommandSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  float left_mps = 0;
  float right_mps = 0;
  std::string source;
};

struct RobotStateSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  LinkStatus link = LinkStatus::Disconnected;
  double x_m = 0;
  double y_m = 0;
  double theta_rad = 0;
  float v_left_mps = 0;
  float v_right_mps = 0;
  float v_mps = 0;
  float omega_radps = 0;
  float battery_v = 0;
  bool stalled_left = false;
  bool stalled_right = false;
  bool motors_enabled = false;
  bool sonar_enabled = false;
  bool command_timeout = false;
  float commanded_left_mps = 0;
  float commanded_right_mps = 0;
  uint32_t commands_clamped = 0;
  uint32_t commands_rejected = 0;
  uint32_t bad_packets = 0;
  uint32_t sips_received = 0;
  uint32_t reconnects = 0;
};

struct SimTruthSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  double sim_time_s = 0;
  double x_m = 0;
  double y_m = 0;
  double theta_rad = 0;
  float v_mps = 0;
  float omega_radps = 0;
  float clearance_m = 0;
  float distance_travelled_m = 0;
  uint32_t collision_count = 0;
  bool in_contact = false;
  bool front_obstacle = false;  // the true nearest obstacle in the camera's front region
  float front_distance_m = 0;
};

struct ServiceStatusSample {
  std::string robot;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  std::string service;
  std::string host;
  std::string version;
  std::string message;
  int32_t pid = 0;
  ServiceState state = ServiceState::Starting;
  double uptime_s = 0;
};

}  // namespace pmesh::dashboard
