// FuzzyControllerService: the DDS adapter around ControllerCore. It reads SonarScan (each scan
// is one control step) and the latest StereoObstacle, and writes a WheelCommand and a
// ControllerTrace per step, on the service loop (Executor): read -> core -> write. The core's
// ScanWatchdog stops the robot when no scan arrived for scan_timeout_s (and keeps saying so at
// the control rate); the last command on shutdown is a stop.
#pragma once

#include <string>

#include "idl/service/service_context.h"
#include "services/fuzzy_controller/controller_core.h"

namespace pmesh::fuzzy {

struct ServiceConfig {
  ControllerConfig controller;
  double scan_timeout_s = 0.5;  // no SonarScan for this long: publish a stop
  bool use_stereo = true;       // false: sonar only, StereoObstacle is not read
  std::string stereo_robot;     // key of the StereoObstacle samples; empty: the service's robot
};

class FuzzyControllerService {
 public:
  FuzzyControllerService(ServiceContext& context, ServiceConfig config, FuzzyEngine engine);

  // Runs until shutdown is requested; the last command written is a stop. Returns the exit code.
  int run();

 private:
  // Logs and reports (heartbeat) mode changes, not every step.
  void report(const Decision& d);

  ServiceContext& context_;
  ServiceConfig config_;
  ControllerCore core_;
  Mode last_mode_ = Mode::Stopped;
  std::string last_reason_;
};

}  // namespace pmesh::fuzzy
