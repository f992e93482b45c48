// MeshAdapter: the dashboard's thin DDS shell. One Reader per topic the dashboard shows (every
// robot's samples: the model groups them), each with a deeper history than the topic's profile
// so that polling a few times a second loses nothing that arrived; poll() hands every sample and
// each reader's status counters to the MeshModel.
#pragma once

#include <cstddef>

#include "dashboard/mesh_model.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/reader.h"

namespace pmesh::dashboard {

class MeshAdapter {
 public:
  MeshAdapter(Participant& participant, MeshModel& model);

  // Takes everything the readers hold now into the model; returns how many samples that was.
  std::size_t poll();

 private:
  template <typename T>
  std::size_t drain(Reader<T>& reader, MeshTopic topic);

  MeshModel& model_;
  Reader<pmesh_SonarScan> sonar_;
  Reader<pmesh_StereoObstacle> stereo_;
  Reader<pmesh_ControllerTrace> trace_;
  Reader<pmesh_WheelCommand> command_;
  Reader<pmesh_RobotState> state_;
  Reader<pmesh_SimTruth> truth_;
  Reader<pmesh_ServiceStatus> status_;
};

}  // namespace pmesh::dashboard
