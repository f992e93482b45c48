#include "services/fuzzy_controller/map_matcher.h"

#include <algorithm>
#include <cmath>

namespace pmesh::fuzzy {
namespace {

constexpr int kRaysEachSide = 3;      // 7 rays across the cone, as the simulator casts them
constexpr double kMarchStepM = 0.02;  // a ray is followed through the grid in steps of this

// How well the map explains the reading from where it is drawn. A sonar's range is the nearest
// echo in its whole cone, so the map's answer is the nearest obstacle cell any of the cone's rays
// enters (its middle: the surface lies somewhere in the cell). The fit is 1 when that is at the
// range, falling to 0 at hit_band_m off and to -1 at twice that nearer (the beam would have
// echoed off it first); 0 when the map holds nothing within reach (not drawn yet, or a person).
// A reading with no echo fits by -1 when the map holds an obstacle well inside its free range.
double fit(const SonarMap& map, const MapReading& r, const MapMatchConfig& c) {
  const SonarMapConfig& m = map.config();
  const bool hit_possible = r.echo && r.range_m <= m.echo_range_m;
  const double free_to = std::min(r.echo ? r.range_m : m.free_range_m, m.free_range_m);
  const double reach = hit_possible ? r.range_m + c.hit_band_m : free_to - c.miss_margin_m;
  double nearest = INFINITY;
  for (int k = -kRaysEachSide; k <= kRaysEachSide; ++k) {
    const double a = r.heading_rad + r.half_beam_rad * k / kRaysEachSide;
    const double ca = std::cos(a), sa = std::sin(a);
    for (double d = m.cell_m; d <= std::min(reach, nearest); d += kMarchStepM) {
      int ix, iy;
      if (!map.cell_of(r.x_m + d * ca, r.y_m + d * sa, ix, iy)) break;
      if (map.occupied(ix, iy)) {
        nearest = std::min(nearest, d + m.cell_m / 2);
        break;  // the ray ends at the first obstacle
      }
    }
  }
  if (!std::isfinite(nearest)) return 0;
  if (!hit_possible) return -1;
  return std::max(-1.0, 1 - std::abs(nearest - r.range_m) / c.hit_band_m);
}

double score(const SonarMap& map, const std::vector<MapReading>& readings, double dx, double dy,
             double dth, double ax, double ay, const MapMatchConfig& c) {
  double s = 0;
  for (const MapReading& r : readings)
    s += fit(map, corrected(r, dx, dy, dth, ax, ay), c);
  return s;
}

}  // namespace

MapReading corrected(const MapReading& r, double dx_m, double dy_m, double dtheta_rad,
                     double about_x_m, double about_y_m) {
  const double c = std::cos(dtheta_rad), s = std::sin(dtheta_rad);
  const double rx = r.x_m - about_x_m, ry = r.y_m - about_y_m;
  MapReading out = r;
  out.x_m = about_x_m + c * rx - s * ry + dx_m;
  out.y_m = about_y_m + s * rx + c * ry + dy_m;
  out.heading_rad = r.heading_rad + dtheta_rad;
  return out;
}

MatchResult match_to_map(const SonarMap& map, const std::vector<MapReading>& readings,
                         const OdometrySnapshot& robot, const MapMatchConfig& config) {
  MatchResult result;
  result.readings = static_cast<int>(readings.size());
  if (result.readings < config.min_readings || !(config.step_m > 0) || !(config.step_rad > 0))
    return result;
  const int nxy = static_cast<int>(std::floor(config.search_m / config.step_m + 1e-9));
  const int nth = static_cast<int>(std::floor(config.search_rad / config.step_rad + 1e-9));
  const int nforward = config.sideways_only ? 0 : nxy;
  // The offsets' axes: the robot's forward and left, or the map's x and y.
  const double fx = config.sideways_only ? std::cos(robot.theta_rad) : 1.0;
  const double fy = config.sideways_only ? std::sin(robot.theta_rad) : 0.0;
  const double lx = -fy, ly = fx;
  const double ax = robot.x_m, ay = robot.y_m;
  const double none = score(map, readings, 0, 0, 0, ax, ay, config);
  double best = none;
  double best_dx = 0, best_dy = 0, best_dth = 0, best_size = 0;
  for (int it = -nth; it <= nth; ++it) {
    for (int ia = -nforward; ia <= nforward; ++ia) {
      for (int ib = -nxy; ib <= nxy; ++ib) {
        if (ia == 0 && ib == 0 && it == 0) continue;
        const double dx = (ia * fx + ib * lx) * config.step_m;
        const double dy = (ia * fy + ib * ly) * config.step_m;
        const double dth = it * config.step_rad;
        const double s = score(map, readings, dx, dy, dth, ax, ay, config);
        // Of offsets that fit alike, the smallest (a turn of 0.1 rad weighs as 0.1 m).
        const double size = std::hypot(dx, dy, dth);
        if (s > best || (s == best && best > none && size < best_size)) {
          best = s;
          best_dx = dx, best_dy = dy, best_dth = dth, best_size = size;
        }
      }
    }
  }
  result.score_none = none;
  result.score_best = best;
  if (best - none < config.min_advantage) return result;
  result.matched = true;
  result.dx_m = config.gain * best_dx;
  result.dy_m = config.gain * best_dy;
  result.dtheta_rad = config.gain * best_dth;
  return result;
}

}  // namespace pmesh::fuzzy
