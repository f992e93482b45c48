#include "services/fuzzy_controller/echo_points.h"

#include <cmath>

#include "services/fuzzy_controller/robot_frame.h"

namespace pmesh::fuzzy {

EchoPoint on_axis(const SonarRange& r, double range_m) {
  return {r.index, r.x_m + range_m * std::cos(r.heading_rad),
          r.y_m + range_m * std::sin(r.heading_rad), false};
}

std::vector<EchoPoint> axis_echo_points(const SonarSnapshot& sonar, double max_age_s) {
  std::vector<EchoPoint> points;
  for (const SonarRange& r : sonar.readings)
    if (fresh_echo(r, sonar, max_age_s)) points.push_back(on_axis(r, r.range_m));
  return points;
}

std::vector<EchoPoint> map_echo_points(const SonarSnapshot& sonar, double max_age_s,
                                       const SonarMap& map, const OdometrySnapshot& pose) {
  std::vector<EchoPoint> points;
  const RobotFrame frame(pose);
  for (const SonarRange& r : sonar.readings) {
    if (!fresh_echo(r, sonar, max_age_s)) continue;
    EchoPoint p = on_axis(r, r.range_m);
    // The reading as the map draws it.
    const MapReading m = reading_in_map(r, sonar, pose);
    if (const std::optional<MapPoint> cell =
            map.explanation(m.x_m, m.y_m, m.heading_rad, m.half_beam_rad, m.range_m)) {
      // Back into the robot frame.
      const FramePoint seen = frame.to_robot(cell->x_m, cell->y_m);
      p.x_m = seen.x_m;
      p.y_m = seen.y_m;
      p.explained = true;
    }
    points.push_back(p);
  }
  return points;
}

int echo_in_strip(const std::vector<EchoPoint>& echoes, double direction_rad,
                  const PathStrip& strip) {
  const double c = std::cos(-direction_rad), s = std::sin(-direction_rad);
  for (const EchoPoint& e : echoes) {
    if (std::abs(e.x_m) <= strip.half_length_m && std::abs(e.y_m) <= strip.half_body_width_m)
      continue;
    const double x = c * e.x_m - s * e.y_m, y = s * e.x_m + c * e.y_m;  // the strip's frame
    if (x > 0 && x <= strip.length_m && std::abs(y) < strip.half_width_m) return e.sonar;
  }
  return -1;
}

}  // namespace pmesh::fuzzy
