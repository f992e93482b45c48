// SonarTracker: the latest range of each of the 16 sonars (front ring 0-7, rear ring 8-15) with
// the time it was measured. A SIP carries only
// the sonars that fired since the previous SIP, so the bridge keeps the rest from earlier SIPs
// and publishes the whole ring every time, each reading with its age.
//
// Units and "no echo": ranges arrive in robot units (RangeConvFactor, 1 mm on a P3-AT). A range
// at or beyond sonar_max_range_m (5 m; the firmware reports 5000 mm or more when nothing echoed)
// is "no echo": echo = false and range_m = max_range_m. A sonar that has not fired since the
// link came up also reads as no echo, its age counted from when the link came up.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>

#include "services/arcos/sip.h"
#include "services/sip_bridge/robot_parameters.h"

namespace pmesh::sip_bridge {

struct SonarSample {
  uint8_t index = 0;
  double range_m = 0;
  bool echo = false;
  double age_s = 0;
  SonarPose pose;
};

class SonarTracker {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SonarTracker(const RobotParameters& params);

  // Forgets every reading (the link came up again at `now`).
  void reset(Clock::time_point now);

  // Records the sonars a SIP reported, measured at `now`. Indices beyond the ring are ignored
  // and counted.
  void update(std::span<const arcos::SonarRange> fired, Clock::time_point now);

  // The whole ring as of `now`, ordered by index.
  std::array<SonarSample, arcos::p3at::kSonarCount> scan(Clock::time_point now) const;

  uint64_t unknown_indices() const { return unknown_indices_; }

 private:
  struct Latest {
    std::optional<double> range_mm;  // none: never fired since reset
    Clock::time_point at{};
  };
  RobotParameters params_;
  std::array<Latest, arcos::p3at::kSonarCount> latest_{};
  uint64_t unknown_indices_ = 0;
};

}  // namespace pmesh::sip_bridge
