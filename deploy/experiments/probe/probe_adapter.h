// ProbeAdapter: the DDS side of the experiment probe. Subscribes to the topics of one run
// (robot-filtered, each with its profile and the process's --qos overrides, the reader keeping
// more than the last sample so that the probe's own queue never drops what the link delivered),
// converts each sample at the edge into the probe's own types and hands it to RunMetrics.
#pragma once

#include <functional>

#include "ControllerTrace.h"
#include "RobotState.h"
#include "SimTruth.h"
#include "SonarScan.h"
#include "StereoFrame.h"
#include "StereoObstacle.h"
#include "WheelCommand.h"
#include "deploy/experiments/probe/run_metrics.h"
#include "idl/runtime/participant.h"
#include "idl/runtime/reader.h"
#include "idl/service/executor.h"

namespace pmesh::probe {

class ProbeAdapter {
 public:
  using TruthTap = std::function<void(const TruthSample&)>;

  ProbeAdapter(Participant& participant, RunMetrics& metrics, TruthTap tap = {});

  void attach(Executor& executor);
  // Reads the readers' deadline counters into the metrics (call now and then from the loop).
  void update_counters();

 private:
  template <typename T>
  void attach_link(Executor& executor, Reader<T>& reader);

  RunMetrics& metrics_;
  TruthTap tap_;
  Reader<pmesh_StereoFrame> frames_;
  Reader<pmesh_StereoObstacle> obstacles_;
  Reader<pmesh_WheelCommand> commands_;
  Reader<pmesh_SonarScan> sonar_;
  Reader<pmesh_SimTruth> truth_;
  Reader<pmesh_ControllerTrace> traces_;
  Reader<pmesh_RobotState> states_;
};

}  // namespace pmesh::probe
