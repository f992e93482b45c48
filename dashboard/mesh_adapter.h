// MeshAdapter: the dashboard's thin DDS shell. One Reader per topic the dashboard shows (every
// robot's samples: the model groups them), each with a deeper history than the topic's profile
// so that a busy loop loses nothing that arrived. On the service loop (attach) every sample goes
// to the MeshModel as it arrives, converted to the dashboard's own types (mesh_conversion.h);
// update_counters() hands the readers' status counters over before a frame.
#pragma once

#include <cstddef>

#include "dashboard/mesh_model.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/reader.h"
#include "idl/service/executor.h"

namespace pmesh::dashboard {

class MeshAdapter {
 public:
  MeshAdapter(Participant& participant, MeshModel& model);

  // Registers every reader on `executor`: its samples go to the model in the loop's thread.
  void attach(Executor& executor);

  // Hands each reader's status counters (matched writers, deadline misses) to the model.
  void update_counters();

 private:
  template <typename T>
  void attach(Executor& executor, Reader<T>& reader);
  template <typename T>
  void update_counters(Reader<T>& reader, MeshTopic topic);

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
