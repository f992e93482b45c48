// TurnClearance: whether a turn in place would swing the body into something beside it (an
// option of the controller, off by default; the published controller has no such check).
//
// The benchmark found the turn hold's turn in place to be a cause of static collisions: the
// robot stops with the front blocked and spins, and a corner of its body (0.36 m from the centre
// of rotation, farther than the sides and the front) sweeps into a box or a wall beside it that
// none of the three inputs sees. The check uses the whole ring, rear sonars included: each fresh
// echo nearer than near_m becomes three points across its cone, and the body's footprint (grown
// by margin_m) is turned in small steps up to check_angle_rad each way. A way that meets no point
// is clear. When the wanted way is not, the robot first moves to free it: forward when the point
// that blocks it lies behind the centre and the forward sonars read at least creep_front_m, back
// when it lies ahead and the rear sonars read at least rear_clear_m (the rule base chose that way,
// and turning the other way fights it: the robot swings between the two). Only when it cannot
// move does it turn the other way if that is clear, or, boxed in, stand still. No DDS.
#pragma once

#include <optional>
#include <vector>

#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct TurnClearanceConfig {
  double half_length_m = 0.26;  // the footprint about the centre of rotation (body 508 x 497 mm)
  double half_width_m = 0.26;   // (the wheels stand out a little)
  double margin_m = 0.04;
  double check_angle_rad = 0.6;  // a turn is clear when the body can turn this far
  double near_m = 1.0;           // echoes nearer than this (from the transducer) are checked
  double reverse_mps = 0.1;      // the speed of a move that frees a turn, either way
  double rear_clear_m = 0.3;
  std::vector<int> rear_sonars{10, 11, 12, 13};
  double creep_front_m = 0.45;
  std::vector<int> front_sonars{2, 3, 4, 5};
  double max_reading_age_s = 1.0;
};

struct TurnPlan {
  enum class Action { Turn, Forward, Reverse, Stand };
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
  // The first of `points` the body meets turning `direction` (nullopt: none within the angle).
  std::optional<Point> first_blocker(const std::vector<Point>& points, int direction) const;
  std::vector<Point> echo_points(const SonarSnapshot& sonar) const;

  // The rear sonars have fresh readings and none echoes nearer than rear_clear_m: the robot
  // may back off.
  bool rear_clear(const SonarSnapshot& sonar) const;
  // The forward sonars have fresh readings and none echoes nearer than creep_front_m.
  bool front_clear(const SonarSnapshot& sonar) const;

  const TurnClearanceConfig& config() const { return config_; }

 private:
  struct Sweep {
    double angle = 0;
    std::optional<Point> blocker;
  };
  Sweep sweep(const std::vector<Point>& points, int direction) const;
  bool group_clear(const SonarSnapshot& sonar, const std::vector<int>& group, double clear_m) const;

  TurnClearanceConfig config_;
};

}  // namespace pmesh::fuzzy
