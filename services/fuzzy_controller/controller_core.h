// ControllerCore: one controller step without DDS: fuse the sensors into the three inputs, run
// the fuzzy engine, apply the safety policy and the turn hold, and say what was decided and why.
//
// Turn hold (the hysteresis that stops dithering): while the front is blocked
// (front < blocked_front_m) and the rule base's output neither drives forward nor turns
// decisively (blended rules cancelling out), the core turns in place at turn_mps the way it last
// turned decisively (or the preferred way, left, when it never has). A decisive output from the
// rule base is always followed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "services/fuzzy_controller/fuzzy_engine.h"
#include "services/fuzzy_controller/input_fusion.h"
#include "services/fuzzy_controller/safety_policy.h"
#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct TurnHoldConfig {
  bool enabled = true;
  double blocked_front_m = 0.6;   // front nearer than this counts as blocked
  double min_turn_mps = 0.06;     // |right - left| / 2 at least this is a decisive turn
  double max_forward_mps = 0.06;  // (left + right) / 2 above this is driving on, not stuck
  double turn_mps = 0.2;          // wheel speed of the held turn in place
  int preferred_direction = +1;   // +1 left (counter-clockwise), -1 right
};

struct ControllerConfig {
  FusionConfig fusion;
  SafetyConfig safety;
  TurnHoldConfig turn_hold;
};

struct Decision {
  uint64_t sonar_seq = 0;
  uint64_t stereo_seq = 0;
  FusedInputs inputs;
  double fuzzy_left_mps = 0;  // the engine's output (0 when it did not run)
  double fuzzy_right_mps = 0;
  double left_mps = 0;  // what to command
  double right_mps = 0;
  Mode mode = Mode::Stopped;
  std::string reason;
  double inference_time_s = 0;
  std::vector<RuleFiring> rules;  // every rule's activation (empty when the engine did not run)
};

class ControllerCore {
 public:
  ControllerCore(FuzzyEngine engine, ControllerConfig config = {});

  // One step at `now_ns` for a new scan and the latest stereo result (if any).
  Decision step(const SonarSnapshot& sonar, const std::optional<StereoSnapshot>& stereo,
                int64_t now_ns);

  // A stop decided outside a step (no scan for too long, shutdown).
  static Decision stop(std::string reason);

  const ControllerConfig& config() const { return config_; }
  FuzzyEngine& engine() { return engine_; }

 private:
  void apply_turn_hold(Decision& d);

  FuzzyEngine engine_;
  ControllerConfig config_;
  InputFusion fusion_;
  SafetyPolicy safety_;
  int last_turn_ = 0;  // sign of the last decisive turn, 0 when none yet
};

}  // namespace pmesh::fuzzy
