#include "dashboard/mesh_adapter.h"

#include "dashboard/mesh_conversion.h"
#include "idl/runtime/clock.h"

namespace pmesh::dashboard {
namespace {

// The reader side of the topic's profile, keeping more than the last sample: while the loop draws
// a frame, keep-last-1 would drop samples that arrive meanwhile and count them as lost.
// History depth is the reader's own business; it does not affect matching.
template <typename T>
ReaderOptions deep(Participant& participant) {
  using Traits = TopicTraits<T>;
  QosSettings qos = participant.qos_for(Traits::name, Traits::qos_kind, Traits::nominal_period);
  if (qos.history_depth != 0) qos.history_depth = std::max(qos.history_depth, 64);
  return ReaderOptions{.qos = qos, .robot = {}};
}

}  // namespace

MeshAdapter::MeshAdapter(Participant& participant, MeshModel& model)
    : model_(model),
      sonar_(participant, deep<pmesh_SonarScan>(participant)),
      stereo_(participant, deep<pmesh_StereoObstacle>(participant)),
      trace_(participant, deep<pmesh_ControllerTrace>(participant)),
      command_(participant, deep<pmesh_WheelCommand>(participant)),
      state_(participant, deep<pmesh_RobotState>(participant)),
      truth_(participant, deep<pmesh_SimTruth>(participant)),
      status_(participant, deep<pmesh_ServiceStatus>(participant)) {}

template <typename T>
void MeshAdapter::attach(Executor& executor, Reader<T>& reader) {
  executor.add_reader(reader, [this](const T& sample, const dds_sample_info_t& info) {
    model_.on_sample(from_idl(sample), now_ns(), info.publication_handle);
  });
}

void MeshAdapter::attach(Executor& executor) {
  attach(executor, sonar_);
  attach(executor, stereo_);
  attach(executor, trace_);
  attach(executor, command_);
  attach(executor, state_);
  attach(executor, truth_);
  attach(executor, status_);
}

template <typename T>
void MeshAdapter::update_counters(Reader<T>& reader, MeshTopic topic) {
  const ReaderStatus status = reader.status();
  model_.on_reader_counters(topic, ReaderCounters{status.matched_writers, status.deadline_missed});
}

void MeshAdapter::update_counters() {
  update_counters(sonar_, MeshTopic::SonarScan);
  update_counters(stereo_, MeshTopic::StereoObstacle);
  update_counters(trace_, MeshTopic::ControllerTrace);
  update_counters(command_, MeshTopic::WheelCommand);
  update_counters(state_, MeshTopic::RobotState);
  update_counters(truth_, MeshTopic::SimTruth);
  update_counters(status_, MeshTopic::ServiceStatus);
}

}  // namespace pmesh::dashboard
