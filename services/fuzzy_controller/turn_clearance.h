// TurnClearance: whether a turn in place would swing the body into something beside it (an
// option of the controller, off by default; the published controller has no such check).
//
// The benchmark found the turn hold's turn in place to be a cause of static collisions: the
// robot stops with the front blocked and spins, and a corner of its body (0.36 m from the centre
// of rotation, farther than the sides and the front) sweeps into a box or a wall beside it that
// none of the three inputs sees. The check uses the whole ring, rear sonars included: each fresh
// echo nearer than near_m becomes three points across its cone, and the body's footprint (grown
// by margin_m) is turned in small steps up to check_angle_rad each way. A way that meets no point
// is clear. When neither is, the robot backs off (the point blocking the turn lies ahead of the
// centre, and the rear sonars read at least rear_clear_m) or, boxed in, stands still. No DDS.
#pragma once

#include <vector>

#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct TurnClearanceConfig {
  double half_length_m = 0.26;  // the footprint about the centre of rotation (body 508 x 497 mm)
  double half_width_m = 0.26;   // (the wheels stand out a little)
  double margin_m = 0.04;
  double check_angle_rad = 0.6;  // a turn is clear when the body can turn this far
  double near_m = 1.0;           // echoes nearer than this (from the transducer) are checked
  double reverse_mps = 0.1;
  double rear_clear_m = 0.3;
  std::vector<int> rear_sonars{10, 11, 12, 13};
  double max_reading_age_s = 1.0;
};

struct TurnPlan {
  enum class Action { Turn, Reverse, Stand };
  Action action = Action::Turn;
  int direction = 0;  // Turn: +1 left (counter-clockwise), -1 right
};

class TurnClearance {
 public:
  explicit TurnClearance(TurnClearanceConfig config = {}) : config_(config) {}

  // What to do instead of (or as) a turn in place `wanted` (+1 left, -1 right).
  TurnPlan plan(const SonarSnapshot& sonar, int wanted) const;

  // How far (radians, up to check_angle_rad) the body turns `direction` before meeting one of
  // `points` (robot frame); check_angle_rad when it meets none.
  struct Point {
    double x = 0, y = 0;
  };
  double free_angle(const std::vector<Point>& points, int direction) const;
  std::vector<Point> echo_points(const SonarSnapshot& sonar) const;

  // The rear sonars have fresh readings and none echoes nearer than rear_clear_m: the robot
  // may back off.
  bool rear_clear(const SonarSnapshot& sonar) const;

  const TurnClearanceConfig& config() const { return config_; }

 private:
  TurnClearanceConfig config_;
};

}  // namespace pmesh::fuzzy
