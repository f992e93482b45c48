#include "services/fuzzy_controller/controller_core.h"

#include <chrono>
#include <cmath>

namespace pmesh::fuzzy {

ControllerCore::ControllerCore(FuzzyEngine engine, ControllerConfig config)
    : engine_(std::move(engine)),
      config_(std::move(config)),
      fusion_(config_.fusion),
      safety_(config_.safety) {}

Decision ControllerCore::stop(std::string reason) {
  Decision d;
  d.mode = Mode::Stopped;
  d.reason = std::move(reason);
  return d;
}

Decision ControllerCore::step(const SonarSnapshot& sonar,
                              const std::optional<StereoSnapshot>& stereo, int64_t now_ns) {
  Decision d;
  d.sonar_seq = sonar.seq;
  if (auto bad = safety_.check_scan(sonar, now_ns)) {
    d.mode = bad->mode;
    d.reason = std::move(bad->reason);
    return d;
  }
  d.inputs = fusion_.fuse(sonar, stereo, now_ns);
  d.stereo_seq = d.inputs.stereo_seq;
  if (auto missing = safety_.check_inputs(d.inputs)) {
    d.mode = missing->mode;
    d.reason = std::move(missing->reason);
    return d;
  }

  const auto start = std::chrono::steady_clock::now();
  EngineResult result = engine_.evaluate(
      {d.inputs.left_front.value_m, d.inputs.right_front.value_m, d.inputs.front.value_m});
  d.inference_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  d.fuzzy_left_mps = result.left_mps;
  d.fuzzy_right_mps = result.right_mps;
  d.rules = std::move(result.rules);

  if (auto bad = safety_.check_output(d.fuzzy_left_mps, d.fuzzy_right_mps)) {
    d.mode = bad->mode;
    d.reason = std::move(bad->reason);
    return d;
  }
  if (auto emergency = safety_.check_emergency(sonar, config_.fusion.max_reading_age_s)) {
    d.mode = emergency->mode;
    d.reason = std::move(emergency->reason);
    return d;
  }
  const bool stereo_front = d.inputs.front.source == Source::Stereo;
  d.mode = stereo_front ? Mode::Normal : Mode::Degraded;
  d.reason = stereo_front ? "front from stereo" : "front from forward sonars";
  if (!d.inputs.note.empty()) d.reason += ": " + d.inputs.note;
  d.left_mps = d.fuzzy_left_mps;
  d.right_mps = d.fuzzy_right_mps;
  apply_turn_hold(d);
  return d;
}

void ControllerCore::apply_turn_hold(Decision& d) {
  const TurnHoldConfig& c = config_.turn_hold;
  const double forward = (d.left_mps + d.right_mps) / 2;
  const double turn = (d.right_mps - d.left_mps) / 2;
  if (std::abs(turn) >= c.min_turn_mps) {
    last_turn_ = turn > 0 ? +1 : -1;
    return;
  }
  if (!c.enabled || d.inputs.front.value_m >= c.blocked_front_m || forward > c.max_forward_mps)
    return;
  const int direction = last_turn_ != 0 ? last_turn_ : (c.preferred_direction >= 0 ? +1 : -1);
  d.left_mps = -direction * c.turn_mps;
  d.right_mps = direction * c.turn_mps;
  d.reason += direction > 0 ? "; front blocked, rules undecided: holding the left turn"
                            : "; front blocked, rules undecided: holding the right turn";
}

}  // namespace pmesh::fuzzy
