#include "deploy/experiments/probe/probe_adapter.h"

#include <algorithm>
#include <string>

#include "idl/runtime/clock.h"

namespace pmesh::probe {
namespace {

// The topic's profile as this process sees it (with --qos), keeping `depth` samples at least:
// history depth is the reader's own business and does not affect matching.
template <typename T>
ReaderOptions deep(Participant& participant, int depth) {
  using Traits = TopicTraits<T>;
  QosSettings qos = participant.qos_for(Traits::name, Traits::qos_kind, Traits::nominal_period);
  if (qos.history_depth != 0) qos.history_depth = std::max(qos.history_depth, depth);
  return ReaderOptions{.qos = qos, .robot = participant.robot()};
}

template <typename T>
uint64_t payload_bytes(const T&) {
  return sizeof(T);
}
uint64_t payload_bytes(const pmesh_StereoFrame& f) {
  return sizeof(pmesh_StereoFrame) + f.left._length + f.right._length;
}

ControlMode mode_of(pmesh_ControllerMode m) {
  switch (m) {
    case pmesh_MODE_NORMAL:
      return ControlMode::kNormal;
    case pmesh_MODE_DEGRADED:
      return ControlMode::kDegraded;
    case pmesh_MODE_STOPPED:
      return ControlMode::kStopped;
    case pmesh_MODE_EMERGENCY:
      return ControlMode::kEmergency;
  }
  return ControlMode::kStopped;
}

TruthSample from_idl(const pmesh_SimTruth& t, int64_t received_ns) {
  return TruthSample{.sim_time_s = t.sim_time_s,
                     .x_m = t.x_m,
                     .y_m = t.y_m,
                     .v_mps = t.v_mps,
                     .clearance_m = t.clearance_m,
                     .distance_travelled_m = t.distance_travelled_m,
                     .collision_count = t.collision_count,
                     .received_ns = received_ns};
}

}  // namespace

ProbeAdapter::ProbeAdapter(Participant& participant, RunMetrics& metrics, TruthTap tap)
    : metrics_(metrics),
      tap_(std::move(tap)),
      frames_(participant, deep<pmesh_StereoFrame>(participant, 8)),
      obstacles_(participant, deep<pmesh_StereoObstacle>(participant, 64)),
      commands_(participant, deep<pmesh_WheelCommand>(participant, 64)),
      sonar_(participant, deep<pmesh_SonarScan>(participant, 64)),
      truth_(participant, deep<pmesh_SimTruth>(participant, 256)),
      traces_(participant, deep<pmesh_ControllerTrace>(participant, 64)),
      states_(participant, deep<pmesh_RobotState>(participant, 64)) {
  for (const char* topic : {"StereoFrame", "StereoObstacle", "WheelCommand", "SonarScan"})
    metrics_.expect_link(topic);
}

template <typename T>
void ProbeAdapter::attach_link(Executor& executor, Reader<T>& reader) {
  executor.add_reader(reader, [this](const T& sample, const dds_sample_info_t& info) {
    metrics_.on_link(std::string(TopicTraits<T>::name),
                     LinkSample{.writer = info.publication_handle,
                                .seq = sample.seq,
                                .stamp_ns = sample.stamp_ns,
                                .received_ns = now_ns(),
                                .bytes = payload_bytes(sample)});
  });
}

void ProbeAdapter::attach(Executor& executor) {
  attach_link(executor, frames_);
  attach_link(executor, obstacles_);
  attach_link(executor, commands_);
  attach_link(executor, sonar_);
  executor.add_reader(truth_, [this](const pmesh_SimTruth& t, const dds_sample_info_t&) {
    const TruthSample s = from_idl(t, now_ns());
    metrics_.on_truth(s);
    if (tap_) tap_(s);
  });
  executor.add_reader(traces_, [this](const pmesh_ControllerTrace& t, const dds_sample_info_t&) {
    metrics_.on_trace(TraceSample{.mode = mode_of(t.mode), .received_ns = now_ns()});
  });
  executor.add_reader(states_, [this](const pmesh_RobotState& s, const dds_sample_info_t&) {
    metrics_.on_bridge(BridgeSample{.command_timeout = s.command_timeout, .received_ns = now_ns()});
  });
}

void ProbeAdapter::update_counters() {
  metrics_.on_deadline_count("StereoFrame", frames_.status().deadline_missed);
  metrics_.on_deadline_count("StereoObstacle", obstacles_.status().deadline_missed);
  metrics_.on_deadline_count("WheelCommand", commands_.status().deadline_missed);
  metrics_.on_deadline_count("SonarScan", sonar_.status().deadline_missed);
}

}  // namespace pmesh::probe
