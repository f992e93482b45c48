// EchoPoint: where an echo of the scan lies, in the robot frame, for the route follower's path
// check. A sonar says only how far the nearest thing in its 30-degree cone is, not where in the
// cone. On the beam's axis is the only guess without a map; but with the robot off a doorway's
// middle, the frame at a cone's edge is then put in the body's path, and the follower hands the
// doorway back to the rule base, which turns away from it (the benchmark's doorways_22: 60 s in
// front of a 0.78 m door). With goal mode's sonar map, an echo the map explains (a drawn
// obstacle cell on its arc, SonarMap::explanation) is put on that cell instead. What is not drawn
// yet (a person stepping in) stays on the axis, and the emergency stop and the turn clearance
// still act on the measured ranges. No DDS.
#pragma once

#include <vector>

#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/sensor_snapshot.h"
#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct EchoPoint {
  int sonar = -1;
  double x_m = 0, y_m = 0;  // robot frame (x forward, y left)
  bool explained = false;   // put where the map explains it, not on the axis
};

// Reading r's transducer's beam axis at range_m, in the robot frame (not explained).
EchoPoint on_axis(const SonarRange& r, double range_m);

// Every fresh echo (fresh_echo with max_age_s) on its beam's axis at its range.
std::vector<EchoPoint> axis_echo_points(const SonarSnapshot& sonar, double max_age_s);

// The same echoes, each where `map` explains it as seen from the robot at `pose` (in the map's
// frame, as the map was drawn), else on its axis.
std::vector<EchoPoint> map_echo_points(const SonarSnapshot& sonar, double max_age_s,
                                       const SonarMap& map, const OdometrySnapshot& pose);

// The body's path turned `direction_rad` from the heading: a strip half_width_m each side, from
// the body's centre (an echo beside the front corners is in the way as much as one ahead of
// them) to length_m on. The first echo in it (its sonar number), -1 none; an echo inside the
// body itself (the robot's own frame, half_length_m by half_body_width_m) is none.
struct PathStrip {
  double half_length_m = 0.26;  // the body about its centre (508 x 497 mm)
  double half_body_width_m = 0.25;
  double half_width_m = 0.25;  // the strip's
  double length_m = 0.76;
};
int echo_in_strip(const std::vector<EchoPoint>& echoes, double direction_rad,
                  const PathStrip& strip);

}  // namespace pmesh::fuzzy
