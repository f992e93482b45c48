// Sonar scans and stereo results for the fuzzy controller's unit tests.
#pragma once

#include <array>

#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy::testing {

constexpr int64_t kNow = 1'000'000'000'000;  // the step's time in every test

// A scan stamped at kNow with the eight front sonars at the given ranges (5 m = no echo).
inline SonarSnapshot scan(std::array<double, 8> ranges, double age_s = 0.05) {
  SonarSnapshot s;
  s.seq = 7;
  s.stamp_ns = kNow;
  s.max_range_m = 5.0;
  for (int i = 0; i < 8; ++i) {
    const bool echo = ranges[i] < 5.0;
    s.readings.push_back({i, echo ? ranges[i] : 5.0, echo, age_s});
  }
  return s;
}

inline SonarSnapshot clear_scan() {
  return scan({5, 5, 5, 5, 5, 5, 5, 5});
}

inline StereoSnapshot stereo(double distance, double age_s = 0.05, bool obstacle = true) {
  StereoSnapshot s;
  s.seq = 42;
  s.stamp_ns = kNow - static_cast<int64_t>(age_s * 1e9);
  s.obstacle = obstacle;
  s.front_distance_m = distance;
  return s;
}

}  // namespace pmesh::fuzzy::testing
