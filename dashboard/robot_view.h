// RobotView: everything the mesh says about one robot at one instant, as plain C++ values the
// widgets draw from: the latest sample of each topic (with how old it is and whether it is
// stale), each service's heartbeat, per-topic health and the short histories. MeshModel makes
// them; widgets never see DDS types or loans.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pmesh::dashboard {

// The dashboard's own copies of the mesh's enums (the adapter maps the topic types' values to
// these, in mesh_conversion.cc).
enum class InputSource { None, Sonar, Stereo };
enum class ControllerMode { Normal, Degraded, Stopped, Emergency };
enum class LinkStatus { Disconnected, Connecting, Connected, Reconnecting };
enum class ServiceState { Starting, Running, Degraded, Stopping, Stopped };

// The topics the dashboard follows, in the order the health table lists them.
enum class MeshTopic {
  SonarScan,
  StereoObstacle,
  ControllerTrace,
  WheelCommand,
  RobotState,
  SimTruth,
  ServiceStatus
};
inline constexpr std::size_t kTopicCount = 7;
const char* topic_name(MeshTopic topic);

// When a sample counts as stale: no newer one within this many seconds.
inline constexpr double kStaleAfterS = 1.0;
// A service is gone when its heartbeat (1 Hz) has been silent this long.
inline constexpr double kServiceGoneAfterS = 3.0;

// Bookkeeping of one latest sample.
struct Freshness {
  uint64_t seq = 0;
  int64_t stamp_ns = 0;     // the source's timestamp
  int64_t received_ns = 0;  // when the dashboard took it
  double age_s = 0;  // how old the data is: by its source stamp or its arrival, whichever is older
  bool stale = false;
};

struct SonarBeam {
  int index = 0;
  float range_m = 0;
  bool echo = false;
  float heading_rad = 0;  // beam axis, robot frame, counter-clockwise from forward
};

struct SonarData {
  Freshness fresh;
  float min_range_m = 0;
  float max_range_m = 0;
  std::vector<SonarBeam> beams;  // by index
};

struct StereoData {
  Freshness fresh;
  bool obstacle = false;
  float front_distance_m = 0;
  float disparity_px = 0;
  uint32_t contour_points = 0;
  uint32_t matched_points = 0;
  float processing_time_s = 0;
};

struct TraceData {
  Freshness fresh;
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

struct CommandData {
  Freshness fresh;
  float left_mps = 0;
  float right_mps = 0;
  std::string source;
};

struct StateData {
  Freshness fresh;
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

struct TruthData {
  Freshness fresh;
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
  // The simulator's truth for the stereo front distance (what stereo-depth should measure).
  bool front_obstacle = false;
  float front_distance_m = 0;
};

struct ServiceData {
  Freshness fresh;
  std::string service;
  std::string host;
  std::string version;
  std::string message;
  int32_t pid = 0;
  ServiceState state = ServiceState::Starting;
  double uptime_s = 0;
  bool alive = false;  // a heartbeat within kServiceGoneAfterS and not STOPPED
};

struct TopicHealthRow {
  MeshTopic topic = MeshTopic::SonarScan;
  bool seen = false;             // any sample of this robot yet
  double rate_hz = 0;            // over the last few seconds
  double age_s = 0;              // since the last sample arrived
  uint64_t received = 0;         // since start or the last reset
  uint64_t lost = 0;             // gaps in this robot's sequence numbers
  uint32_t writers = 0;          // writers the dashboard's reader matched (all robots)
  uint64_t deadline_missed = 0;  // the reader's deadline misses (all robots)
};

struct RobotView {
  std::string robot;
  int64_t now_ns = 0;
  std::optional<SonarData> sonar;
  std::optional<StereoData> stereo;
  std::optional<TraceData> trace;
  std::optional<CommandData> command;
  std::optional<StateData> state;
  std::optional<TruthData> truth;
  std::vector<ServiceData> services;  // by name
  std::array<TopicHealthRow, kTopicCount> health{};
  // Histories, oldest first, one point per quarter second.
  std::vector<float> front_history;        // the controller's front-distance input, metres
  std::vector<float> stereo_history;       // the stereo front distance, metres
  std::vector<float> left_wheel_history;   // measured left wheel speed, m/s
  std::vector<float> right_wheel_history;  // measured right wheel speed, m/s
};

}  // namespace pmesh::dashboard
