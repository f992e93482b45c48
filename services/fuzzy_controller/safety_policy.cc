#include "services/fuzzy_controller/safety_policy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pmesh::fuzzy {
namespace {

std::string format(const char* fmt, auto... args) {
  char text[160];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

}  // namespace

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::Normal:
      return "normal";
    case Mode::Degraded:
      return "degraded";
    case Mode::Stopped:
      return "stopped";
    case Mode::Emergency:
      return "emergency";
  }
  return "?";
}

SafetyPolicy::SafetyPolicy(SafetyConfig config) : config_(std::move(config)) {}

std::optional<SafetyStop> SafetyPolicy::check_scan(const SonarSnapshot& scan,
                                                   int64_t now_ns) const {
  const double max_range = scan.max_range_m;
  if (!std::isfinite(max_range) || max_range <= 0 || max_range > config_.absurd_range_m) {
    return SafetyStop{Mode::Stopped, format("rejected scan: max range %g m", max_range)};
  }
  if (scan.readings.empty()) return SafetyStop{Mode::Stopped, "rejected scan: no sonar readings"};
  for (const SonarRange& r : scan.readings) {
    if (!std::isfinite(r.range_m) || r.range_m < 0 || r.range_m > config_.absurd_range_m) {
      return SafetyStop{Mode::Stopped,
                        format("rejected scan: sonar %d range %g m", r.index, r.range_m)};
    }
    // A slightly negative age is clock jitter between hosts; more is nonsense.
    if (!std::isfinite(r.age_s) || r.age_s < -kAgeJitterS) {
      return SafetyStop{Mode::Stopped,
                        format("rejected scan: sonar %d age %g s", r.index, r.age_s)};
    }
  }
  const double age_s = static_cast<double>(now_ns - scan.stamp_ns) * 1e-9;
  if (!(age_s <= config_.max_scan_age_s)) {
    return SafetyStop{Mode::Stopped, format("stale scan: %.2f s old", age_s)};
  }
  return std::nullopt;
}

std::optional<SafetyStop> SafetyPolicy::check_inputs(const FusedInputs& inputs) const {
  const bool l = inputs.left_front.source != Source::None;
  const bool r = inputs.right_front.source != Source::None;
  const bool f = inputs.front.source != Source::None;
  if (!l && !r && !f) return SafetyStop{Mode::Stopped, "all inputs stale: no fresh sonar reading"};
  if (!l) return SafetyStop{Mode::Stopped, "left_front stale: no fresh sonar reading"};
  if (!r) return SafetyStop{Mode::Stopped, "right_front stale: no fresh sonar reading"};
  if (!f) return SafetyStop{Mode::Stopped, "front stale: no fresh stereo or sonar reading"};
  return std::nullopt;
}

std::optional<SafetyStop> SafetyPolicy::check_emergency(const SonarSnapshot& scan,
                                                        double max_reading_age_s) const {
  const SonarRange* nearest = nullptr;
  for (const SonarRange& r : scan.readings) {
    if (!fresh_echo(r, scan, max_reading_age_s)) continue;
    const auto& group = config_.emergency_sonars;
    if (!in_group(group, r.index)) continue;
    if (r.range_m < config_.emergency_stop_m && (!nearest || r.range_m < nearest->range_m))
      nearest = &r;
  }
  if (!nearest) return std::nullopt;
  return SafetyStop{Mode::Emergency,
                    format("emergency stop: sonar %d reads %.2f m < %.2f m", nearest->index,
                           nearest->range_m, config_.emergency_stop_m)};
}

std::optional<SafetyStop> SafetyPolicy::check_output(double left_mps, double right_mps) const {
  const double limit = config_.max_wheel_mps;
  if (!std::isfinite(left_mps) || !std::isfinite(right_mps) || std::abs(left_mps) > limit ||
      std::abs(right_mps) > limit) {
    return SafetyStop{Mode::Stopped, format("rejected engine output: left %g m/s, right %g m/s",
                                            left_mps, right_mps)};
  }
  return std::nullopt;
}

}  // namespace pmesh::fuzzy
