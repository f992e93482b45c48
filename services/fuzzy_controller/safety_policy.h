// SafetyPolicy: decides when the robot must not move, whatever the rule base says.
//
//   - a scan with a NaN, infinite, negative or absurd range, age or max range is rejected:
//     stopped, and the reason names the sonar and the value;
//   - a scan older than max_scan_age_s is stale: stopped;
//   - an input with no fresh reading (source NONE) stops the robot; when all three are missing
//     the reason says all inputs are stale;
//   - any fresh echo on an emergency sonar (default the forward ones, 2..5) nearer than
//     emergency_stop_m overrides the fuzzy output with zero: mode emergency;
//   - an engine output that is not finite or beyond max_wheel_mps is rejected: stopped.
// No SonarScan at all for a while is ScanWatchdog's (through ControllerCore::on_idle); the DDS
// adapter adds only the stop on shutdown.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "services/fuzzy_controller/input_fusion.h"
#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

enum class Mode { Normal, Degraded, Stopped, Emergency };

const char* to_string(Mode mode);

struct SafetyConfig {
  double emergency_stop_m = 0.25;
  std::vector<int> emergency_sonars{2, 3, 4, 5};
  double max_scan_age_s = 0.5;   // a scan older than this (stamp to step) is stale
  double absurd_range_m = 20.0;  // no Pioneer sonar reads beyond this
  double max_wheel_mps = 0.75;   // beyond the P3-AT's top speed: the rule base is broken
};

struct SafetyStop {
  Mode mode = Mode::Stopped;  // Stopped or Emergency
  std::string reason;
};

class SafetyPolicy {
 public:
  explicit SafetyPolicy(SafetyConfig config = {});

  // The scan itself: rejected values and staleness.
  std::optional<SafetyStop> check_scan(const SonarSnapshot& scan, int64_t now_ns) const;
  // The fused inputs: every input must have a source.
  std::optional<SafetyStop> check_inputs(const FusedInputs& inputs) const;
  // The emergency-stop distance on the emergency sonars.
  std::optional<SafetyStop> check_emergency(const SonarSnapshot& scan,
                                            double max_reading_age_s) const;
  // The engine's outputs.
  std::optional<SafetyStop> check_output(double left_mps, double right_mps) const;

  const SafetyConfig& config() const { return config_; }

 private:
  SafetyConfig config_;
};

}  // namespace pmesh::fuzzy
