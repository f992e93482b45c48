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
  // Goal mode with a planned route: write the sonar map and the route as a picture into this
  // directory every map_dump_every_s (map-SSSS.ppm, SSSS the seconds since the start) and at
  // shutdown (map-final.ppm). Empty: no pictures.
  std::string map_dump_dir;
  double map_dump_every_s = 5;
};

class FuzzyControllerService {
 public:
  FuzzyControllerService(ServiceContext& context, ServiceConfig config, FuzzyEngine engine);

  // Runs until shutdown is requested; the last command written is a stop. Returns the exit code.
  int run();

 private:
  // Logs and reports (heartbeat) mode changes, not every step.
  void report(const Decision& d);
  // Writes the map picture `name` (map_dump_dir set); warns once when it cannot.
  void dump_map(const std::string& name);

  ServiceContext& context_;
  ServiceConfig config_;
  ControllerCore core_;
  Mode last_mode_ = Mode::Stopped;
  std::string last_reason_;
  bool dump_failed_ = false;
};

}  // namespace pmesh::fuzzy
