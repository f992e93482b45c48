#include "dashboard/mesh_adapter.h"

#include "dashboard/mesh_conversion.h"
#include "idl/runtime/clock.h"

namespace pmesh::dashboard {
namespace {

// The reader side of the topic's profile, keeping more than the last sample: at the dashboard's
// few polls a second, keep-last-1 would drop samples between polls and count them as lost.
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
std::size_t MeshAdapter::drain(Reader<T>& reader, MeshTopic topic) {
  const int64_t now = now_ns();
  const std::size_t n = reader.take_each([&](const T& sample, const dds_sample_info_t& info) {
    model_.on_sample(from_idl(sample), now, info.publication_handle);
  });
  const ReaderStatus status = reader.status();
  model_.on_reader_counters(topic, ReaderCounters{status.matched_writers, status.deadline_missed});
  return n;
}

std::size_t MeshAdapter::poll() {
  return drain(sonar_, MeshTopic::SonarScan) + drain(stereo_, MeshTopic::StereoObstacle) +
         drain(trace_, MeshTopic::ControllerTrace) + drain(command_, MeshTopic::WheelCommand) +
         drain(state_, MeshTopic::RobotState) + drain(truth_, MeshTopic::SimTruth) +
         drain(status_, MeshTopic::ServiceStatus);
}

}  // namespace pmesh::dashboard
