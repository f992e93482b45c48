// The controller core's own copies of what it reads from the mesh: one sonar scan and the latest
// stereo result, in SI units, with their timestamps. The DDS adapter fills them from SonarScan
// and StereoObstacle samples; tests build them directly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pmesh::fuzzy {

struct SonarRange {
  int index = 0;       // transducer number (ARCOS numbering, 0..7 on the front ring)
  double range_m = 0;  // latest range; max range when there was no echo
  bool echo = false;   // false: nothing in range
  double age_s = 0;    // age of the reading at the scan's stamp
  double x_m = 0;      // transducer pose in the robot frame (x forward, y left)
  double y_m = 0;
  double heading_rad = 0;
};

struct SonarSnapshot {
  uint64_t seq = 0;
  int64_t stamp_ns = 0;  // source timestamp of the scan
  double max_range_m = 5.0;
  double beam_width_rad = 0.0;  // full cone angle of one beam
  std::vector<SonarRange> readings;
};

// How far below zero a reading's age may be and still be a reading: clock jitter between the hosts
// that stamped it. More (or NaN) is a broken stamp; the safety policy refuses such a scan.
inline constexpr double kAgeJitterS = 0.5;

// A reading to count at all, echo or not: its age within max_age_s (down to -kAgeJitterS). Every
// rule of the controller that reads the sonar asks this one question, so they agree on which
// readings a scan holds.
inline bool fresh_reading(const SonarRange& r, double max_age_s) {
  return r.age_s >= -kAgeJitterS && r.age_s <= max_age_s;
}

// A reading that is an echo to act on: fresh and a finite range within the sonar's.
inline bool fresh_echo(const SonarRange& r, const SonarSnapshot& sonar, double max_age_s) {
  return r.echo && fresh_reading(r, max_age_s) && r.range_m < sonar.max_range_m &&
         std::isfinite(r.range_m);
}

// Whether transducer `index` is one of `group` (a rule's list of sonars, ARCOS numbering).
inline bool in_group(const std::vector<int>& group, int index) {
  return std::find(group.begin(), group.end(), index) != group.end();
}

// The nearest fresh echo (fresh_echo with max_age_s) of the group's transducers; infinity: none.
inline double nearest_echo_m(const SonarSnapshot& sonar, const std::vector<int>& group,
                             double max_age_s) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const SonarRange& r : sonar.readings)
    if (fresh_echo(r, sonar, max_age_s) && in_group(group, r.index))
      nearest = std::min(nearest, r.range_m);
  return nearest;
}

struct StereoSnapshot {
  uint64_t seq = 0;
  int64_t stamp_ns = 0;   // exposure time of the frame the result is for
  bool obstacle = false;  // false: nothing in range ahead
  double front_distance_m = 0;
  bool too_near = false;  // something nearer than the camera can measure (distance unknown)
};

}  // namespace pmesh::fuzzy
