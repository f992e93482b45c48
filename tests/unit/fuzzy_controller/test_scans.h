// Sonar scans and stereo results for the fuzzy controller's unit tests.
#pragma once

#include <array>
#include <cmath>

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

// The P3-AT's sixteen sonars (services/arcos/README.md): x, y in metres, heading in degrees.
inline constexpr double kPose[16][3] = {
    {0.147, 0.136, 90},    {0.193, 0.119, 50},     {0.227, 0.079, 30},     {0.245, 0.027, 10},
    {0.245, -0.027, -10},  {0.227, -0.079, -30},   {0.193, -0.119, -50},   {0.147, -0.136, -90},
    {-0.144, -0.136, -90}, {-0.189, -0.119, -130}, {-0.223, -0.079, -150}, {-0.241, -0.027, -170},
    {-0.241, 0.027, 170},  {-0.223, 0.079, 150},   {-0.189, 0.119, 130},   {-0.144, 0.136, 90}};

// A scan of the whole ring, front (0-7) and rear (8-15), with the transducers' poses and the
// P3-AT's 30-degree beam.
inline SonarSnapshot ring(const std::array<double, 8>& front, const std::array<double, 8>& rear) {
  SonarSnapshot s = scan(front);
  s.beam_width_rad = 30 * M_PI / 180;
  for (int i = 0; i < 8; ++i) {
    const bool echo = rear[i] < 5.0;
    s.readings.push_back({8 + i, echo ? rear[i] : 5.0, echo, 0.05});
  }
  for (int i = 0; i < 16; ++i) {
    s.readings[i].x_m = kPose[i][0];
    s.readings[i].y_m = kPose[i][1];
    s.readings[i].heading_rad = kPose[i][2] * M_PI / 180;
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
