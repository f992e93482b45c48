#include "services/fuzzy_controller/turn_clearance.h"

#include <algorithm>
#include <cmath>

namespace pmesh::fuzzy {

std::vector<TurnClearance::Point> TurnClearance::echo_points(const SonarSnapshot& sonar) const {
  std::vector<Point> points;
  const double half = sonar.beam_width_rad / 2;
  for (const SonarRange& r : sonar.readings) {
    if (!fresh_echo(r, sonar, config_.max_reading_age_s) || r.range_m >= config_.near_m) continue;
    // The echo lies somewhere across the cone: its middle and two points towards its edges.
    for (const double off : {-0.6 * half, 0.0, 0.6 * half}) {
      const double a = r.heading_rad + off;
      points.push_back({r.x_m + r.range_m * std::cos(a), r.y_m + r.range_m * std::sin(a)});
    }
  }
  return points;
}

TurnClearance::Sweep TurnClearance::sweep(const std::vector<Point>& points, int direction) const {
  const double hl = config_.half_length_m + config_.margin_m;
  const double hw = config_.half_width_m + config_.margin_m;
  // Small steps: a corner moves 1 cm a step, less than the margin.
  const double step = 0.02;
  // A point inside the body itself cannot be an obstacle (an echo from the robot's own frame, a
  // reading below the sonar's range): leave it out rather than forbid every turn. A point in the
  // margin round the body is near enough to be hit by any turn.
  std::vector<Point> outside;
  for (const Point& p : points)
    if (!(std::abs(p.x) <= config_.half_length_m && std::abs(p.y) <= config_.half_width_m))
      outside.push_back(p);
  for (double a = 0; a <= config_.check_angle_rad + 1e-9; a += step) {
    // The body turned by direction * a is the same as the points turned by -direction * a.
    const double c = std::cos(-direction * a), s = std::sin(-direction * a);
    for (const Point& p : outside) {
      const double x = c * p.x - s * p.y, y = s * p.x + c * p.y;
      if (std::abs(x) <= hl && std::abs(y) <= hw) return {std::max(0.0, a - step), p};
    }
  }
  return {config_.check_angle_rad, std::nullopt};
}

double TurnClearance::free_angle(const std::vector<Point>& points, int direction) const {
  return sweep(points, direction).angle;
}

std::optional<TurnClearance::Point> TurnClearance::first_blocker(const std::vector<Point>& points,
                                                                 int direction) const {
  return sweep(points, direction).blocker;
}

bool TurnClearance::group_clear(const SonarSnapshot& sonar, const std::vector<int>& group,
                                double clear_m) const {
  bool any = false;
  for (const SonarRange& r : sonar.readings) {
    if (!in_group(group, r.index)) continue;
    if (!fresh_reading(r, config_.max_reading_age_s)) continue;
    any = true;
    if (fresh_echo(r, sonar, config_.max_reading_age_s) && r.range_m < clear_m) return false;
  }
  return any;  // no fresh reading at all: not known to be clear
}

bool TurnClearance::rear_clear(const SonarSnapshot& sonar) const {
  return group_clear(sonar, config_.rear_sonars, config_.rear_clear_m);
}

bool TurnClearance::front_clear(const SonarSnapshot& sonar) const {
  return group_clear(sonar, config_.front_sonars, config_.creep_front_m);
}

TurnPlan TurnClearance::plan(const SonarSnapshot& sonar, int wanted) const {
  const int want = wanted >= 0 ? +1 : -1;
  const std::vector<Point> points = echo_points(sonar);
  const Sweep wanted_way = sweep(points, want);
  if (!wanted_way.blocker) return {TurnPlan::Action::Turn, want};
  // Free the wanted turn by moving away from what blocks it, if the way is clear.
  if (wanted_way.blocker->x < 0 && front_clear(sonar)) return {TurnPlan::Action::Forward, 0};
  if (wanted_way.blocker->x >= 0 && rear_clear(sonar)) return {TurnPlan::Action::Reverse, 0};
  if (!sweep(points, -want).blocker) return {TurnPlan::Action::Turn, -want};
  return {TurnPlan::Action::Stand, 0};
}

}  // namespace pmesh::fuzzy
