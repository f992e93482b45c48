#include "dashboard/mesh_model.h"

#include <algorithm>
#include <cmath>

namespace pmesh::dashboard {
namespace {

std::size_t slot(MeshTopic topic) {
  return static_cast<std::size_t>(topic);
}

Freshness freshness(uint64_t seq, int64_t stamp_ns, int64_t received_ns) {
  Freshness f;
  f.seq = seq;
  f.stamp_ns = stamp_ns;
  f.received_ns = received_ns;
  return f;
}

// Ages and staleness as of `now_ns`. A source stamp in the future (clock skew) does not make
// data look younger than its arrival.
void age(Freshness& f, int64_t now_ns, double stale_after_s) {
  double a = (now_ns - f.received_ns) * 1e-9;
  if (f.stamp_ns > 0) a = std::max(a, (now_ns - f.stamp_ns) * 1e-9);
  f.age_s = std::max(0.0, a);
  f.stale = f.age_s > stale_after_s;
}

template <typename T>
void age(std::optional<T>& data, int64_t now_ns) {
  if (data) age(data->fresh, now_ns, kStaleAfterS);
}

// Sample strings and floats come from anyone on the mesh: keep them finite for display.
float finite(float v) {
  return std::isfinite(v) ? v : 0.0f;
}

}  // namespace

const char* topic_name(MeshTopic topic) {
  switch (topic) {
    case MeshTopic::SonarScan:
      return "SonarScan";
    case MeshTopic::StereoObstacle:
      return "StereoObstacle";
    case MeshTopic::ControllerTrace:
      return "ControllerTrace";
    case MeshTopic::WheelCommand:
      return "WheelCommand";
    case MeshTopic::RobotState:
      return "RobotState";
    case MeshTopic::SimTruth:
      return "SimTruth";
    case MeshTopic::ServiceStatus:
      return "ServiceStatus";
  }
  return "?";
}

MeshModel::RobotRecord& MeshModel::record(std::string_view robot, MeshTopic topic,
                                          uint64_t writer_id, uint64_t seq, int64_t stamp_ns,
                                          int64_t received_ns) {
  auto it = robots_.find(robot);
  if (it == robots_.end()) it = robots_.emplace(std::string(robot), RobotRecord{}).first;
  it->second.health[slot(topic)].on_sample(writer_id, seq, received_ns, stamp_ns);
  return it->second;
}

void MeshModel::on_sample(const SonarScanSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::SonarScan, writer_id, s.seq, s.stamp_ns, received_ns);
  SonarData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.min_range_m = finite(s.min_range_m);
  d.max_range_m = finite(s.max_range_m);
  for (const auto& reading : s.readings) {
    d.beams.push_back(
        {reading.index, finite(reading.range_m), reading.echo, finite(reading.heading_rad)});
  }
  std::sort(d.beams.begin(), d.beams.end(),
            [](const SonarBeam& a, const SonarBeam& b) { return a.index < b.index; });
  r.sonar = std::move(d);
}

void MeshModel::on_sample(const StereoObstacleSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::StereoObstacle, writer_id, s.seq, s.stamp_ns, received_ns);
  StereoData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.obstacle = s.obstacle;
  d.front_distance_m = finite(s.front_distance_m);
  d.disparity_px = finite(s.disparity_px);
  d.contour_points = s.contour_points;
  d.matched_points = s.matched_points;
  d.processing_time_s = finite(s.processing_time_s);
  if (d.obstacle) r.stereo_front.add(received_ns, d.front_distance_m);
  r.stereo = d;
}

void MeshModel::on_sample(const ControllerTraceSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::ControllerTrace, writer_id, s.seq, s.stamp_ns, received_ns);
  TraceData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.left_front_m = finite(s.left_front_m);
  d.right_front_m = finite(s.right_front_m);
  d.front_m = finite(s.front_m);
  d.left_front_source = s.left_front_source;
  d.right_front_source = s.right_front_source;
  d.front_source = s.front_source;
  d.fuzzy_left_mps = finite(s.fuzzy_left_mps);
  d.fuzzy_right_mps = finite(s.fuzzy_right_mps);
  d.left_mps = finite(s.left_mps);
  d.right_mps = finite(s.right_mps);
  d.mode = s.mode;
  d.reason = s.reason;
  d.inference_time_s = finite(s.inference_time_s);
  r.front.add(received_ns, d.front_m);
  r.trace = std::move(d);
}

void MeshModel::on_sample(const WheelCommandSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::WheelCommand, writer_id, s.seq, s.stamp_ns, received_ns);
  CommandData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.left_mps = finite(s.left_mps);
  d.right_mps = finite(s.right_mps);
  d.source = s.source;
  r.command = std::move(d);
}

void MeshModel::on_sample(const RobotStateSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::RobotState, writer_id, s.seq, s.stamp_ns, received_ns);
  StateData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.link = s.link;
  d.x_m = std::isfinite(s.x_m) ? s.x_m : 0.0;
  d.y_m = std::isfinite(s.y_m) ? s.y_m : 0.0;
  d.theta_rad = std::isfinite(s.theta_rad) ? s.theta_rad : 0.0;
  d.v_left_mps = finite(s.v_left_mps);
  d.v_right_mps = finite(s.v_right_mps);
  d.v_mps = finite(s.v_mps);
  d.omega_radps = finite(s.omega_radps);
  d.battery_v = finite(s.battery_v);
  d.stalled_left = s.stalled_left;
  d.stalled_right = s.stalled_right;
  d.motors_enabled = s.motors_enabled;
  d.sonar_enabled = s.sonar_enabled;
  d.command_timeout = s.command_timeout;
  d.commanded_left_mps = finite(s.commanded_left_mps);
  d.commanded_right_mps = finite(s.commanded_right_mps);
  d.commands_clamped = s.commands_clamped;
  d.commands_rejected = s.commands_rejected;
  d.bad_packets = s.bad_packets;
  d.sips_received = s.sips_received;
  d.reconnects = s.reconnects;
  r.left_wheel.add(received_ns, d.v_left_mps);
  r.right_wheel.add(received_ns, d.v_right_mps);
  r.state = d;
}

void MeshModel::on_sample(const SimTruthSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::SimTruth, writer_id, s.seq, s.stamp_ns, received_ns);
  TruthData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.sim_time_s = std::isfinite(s.sim_time_s) ? s.sim_time_s : 0.0;
  d.x_m = std::isfinite(s.x_m) ? s.x_m : 0.0;
  d.y_m = std::isfinite(s.y_m) ? s.y_m : 0.0;
  d.theta_rad = std::isfinite(s.theta_rad) ? s.theta_rad : 0.0;
  d.v_mps = finite(s.v_mps);
  d.omega_radps = finite(s.omega_radps);
  d.clearance_m = finite(s.clearance_m);
  d.distance_travelled_m = finite(s.distance_travelled_m);
  d.collision_count = s.collision_count;
  d.in_contact = s.in_contact;
  d.front_obstacle = s.front_obstacle && std::isfinite(s.front_distance_m);
  d.front_distance_m = finite(s.front_distance_m);
  r.truth = d;
}

void MeshModel::on_sample(const ServiceStatusSample& s, int64_t received_ns, uint64_t writer_id) {
  auto& r = record(s.robot, MeshTopic::ServiceStatus, writer_id, s.seq, s.stamp_ns, received_ns);
  ServiceData d;
  d.fresh = freshness(s.seq, s.stamp_ns, received_ns);
  d.service = s.service;
  d.host = s.host;
  d.version = s.version;
  d.message = s.message;
  d.pid = s.pid;
  d.state = s.state;
  d.uptime_s = std::isfinite(s.uptime_s) ? s.uptime_s : 0.0;
  r.services[d.service] = std::move(d);
}

void MeshModel::on_reader_counters(MeshTopic topic, const ReaderCounters& counters) {
  readers_[slot(topic)] = counters;
  // A reader that was recreated starts again from zero.
  auto& base = deadline_baseline_[slot(topic)];
  if (counters.deadline_missed < base) base = 0;
}

void MeshModel::reset_counters() {
  for (auto& [name, r] : robots_) {
    for (auto& h : r.health)
      h.reset();
  }
  for (std::size_t i = 0; i < kTopicCount; ++i)
    deadline_baseline_[i] = readers_[i].deadline_missed;
}

std::vector<std::string> MeshModel::robots() const {
  std::vector<std::string> names;
  for (const auto& [name, r] : robots_)
    names.push_back(name);
  return names;
}

RobotView MeshModel::view(const std::string& robot, int64_t now_ns) const {
  RobotView v;
  v.robot = robot;
  v.now_ns = now_ns;
  for (std::size_t i = 0; i < kTopicCount; ++i) {
    auto& row = v.health[i];
    row.topic = static_cast<MeshTopic>(i);
    row.writers = readers_[i].matched_writers;
    row.deadline_missed =
        readers_[i].deadline_missed - std::min(readers_[i].deadline_missed, deadline_baseline_[i]);
  }
  const auto it = robots_.find(robot);
  if (it == robots_.end()) return v;
  const RobotRecord& r = it->second;
  v.sonar = r.sonar;
  v.stereo = r.stereo;
  v.trace = r.trace;
  v.command = r.command;
  v.state = r.state;
  v.truth = r.truth;
  age(v.sonar, now_ns);
  age(v.stereo, now_ns);
  age(v.trace, now_ns);
  age(v.command, now_ns);
  age(v.state, now_ns);
  age(v.truth, now_ns);
  for (const auto& [name, s] : r.services) {
    ServiceData d = s;
    age(d.fresh, now_ns, kServiceGoneAfterS);
    d.alive = !d.fresh.stale && d.state != ServiceState::Stopped;
    v.services.push_back(std::move(d));
  }
  for (std::size_t i = 0; i < kTopicCount; ++i) {
    const TopicHealth& h = r.health[i];
    auto& row = v.health[i];
    row.seen = h.last_received_ns() != 0;
    row.rate_hz = h.rate_hz(now_ns);
    row.age_s = row.seen ? h.age_s(now_ns) : 0.0;
    row.received = h.received();
    row.lost = h.lost();
  }
  constexpr std::size_t kHistory = 240;
  v.front_history = r.front.last(kHistory);
  v.stereo_history = r.stereo_front.last(kHistory);
  v.left_wheel_history = r.left_wheel.last(kHistory);
  v.right_wheel_history = r.right_wheel.last(kHistory);
  return v;
}

}  // namespace pmesh::dashboard
