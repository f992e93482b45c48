// match_to_map: goal mode's correction of the odometry's drift (`--map-localize`, off by
// default). The benchmark found the wheels' forward travel good to 0.1 %, and the heading good
// with the gyro, but the skid-steered body slides sideways out of every turn (about 7 cm per
// radian turned in the simulator, varying from run to run), so a robot that stops at the goal by
// its odometry stands 0.3-1 m from it after a long office route. What it has seen since the start
// says where it is: the readings of the last half second are tried against the sonar map at
// small offsets of the pose, and the offset under which they fit the map best is the drift.
//
// A sonar's range is the nearest echo in its whole cone, so from the shifted pose a reading fits
// as well as the nearest obstacle cell any ray of its cone enters lies at its range: by 1 there,
// by 0 at hit_band_m off, by -1 at twice that nearer (the beam would have echoed off it first).
// Readings of what the map has not drawn (a person walking, a room not seen yet) fit nowhere and
// weigh on no offset. The readings must be tried before they are drawn, or each would fit itself
// where it was drawn.
// No DDS; RouteGuide runs it.
#pragma once

#include <vector>

#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/sonar_map.h"

namespace pmesh::fuzzy {

struct MapMatchConfig {
  double search_m = 0.09;  // offsets tried up to this far each way (sideways, or in x and y)
  double step_m = 0.03;    // in steps of this
  // Sideways only: the offsets lie along the robot's left-right axis. The wheels' forward travel
  // is good to 0.1 %, and versions that shifted in x and y too ended with their correction
  // pointing back along the way in 11 of 12 trial runs, by up to 0.8 m: a wall first seen at a
  // slant is drawn in front of itself (the echo from the cone's edge goes on its axis), and most
  // such walls lie ahead.
  bool sideways_only = true;
  // Turns tried up to this each way (about the robot). 0: the heading is the odometry's, which
  // the gyro keeps good to a few hundredths of a radian; turning as well drifted the heading by
  // 0.03-0.15 rad in the trials.
  double search_rad = 0.0;
  double step_rad = 0.01;
  double hit_band_m = 0.1;     // the fit falls from 1 at the echo's range to 0 this far off
  double miss_margin_m = 0.2;  // a reading without an echo is contradicted this far inside
  double gain = 0.3;           // the share of the best offset applied (the next match refines)
  int min_readings = 12;       // fewer readings to try: no match (too little to go on)
  double min_advantage = 2;    // the best offset must fit by this much more than none
};

struct MatchResult {
  bool matched = false;  // an offset fits clearly better than none (and was applied)
  double dx_m = 0, dy_m = 0, dtheta_rad = 0;  // the correction applied (gain included)
  double score_none = 0, score_best = 0;      // the readings' fits summed
  int readings = 0;
};

// Tries `readings` (drawn from the poses the odometry gave, in the map's frame) against `map` at
// the offsets of `config` about the robot's pose (turning about its position). Returns the
// correction to apply to those poses: the best offset times the gain, or none.
MatchResult match_to_map(const SonarMap& map, const std::vector<MapReading>& readings,
                         const OdometrySnapshot& robot, const MapMatchConfig& config = {});

// The reading as seen from the pose corrected by (dx, dy, dtheta) turning about (about_x,
// about_y).
MapReading corrected(const MapReading& r, double dx_m, double dy_m, double dtheta_rad,
                     double about_x_m, double about_y_m);

}  // namespace pmesh::fuzzy
