#include "services/fuzzy_controller/sonar_map.h"

#include <algorithm>
#include <cmath>

#include "services/fuzzy_controller/robot_frame.h"

namespace pmesh::fuzzy {

SonarMap::SonarMap(SonarMapConfig config) : config_(config) {
  size_ = std::max(1, static_cast<int>(std::ceil(2 * config_.half_extent_m / config_.cell_m)));
  cells_.assign(static_cast<size_t>(size_) * size_, 0.0f);
}

bool SonarMap::cell_of(double x_m, double y_m, int& ix, int& iy) const {
  const double fx = (x_m + config_.half_extent_m) / config_.cell_m;
  const double fy = (y_m + config_.half_extent_m) / config_.cell_m;
  if (!(fx >= 0 && fy >= 0 && fx < size_ && fy < size_)) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

void SonarMap::add(int ix, int iy, double step) {
  float& c = cells_[index(ix, iy)];
  c = static_cast<float>(std::clamp(c + step, -config_.clamp, config_.clamp));
}

int SonarMap::integrate(const SonarSnapshot& sonar, const OdometrySnapshot& pose) {
  const std::vector<MapReading> readings = new_readings(sonar, pose);
  for (const MapReading& r : readings)
    draw(r);
  return static_cast<int>(readings.size());
}

MapReading reading_in_map(const SonarRange& r, const SonarSnapshot& sonar,
                          const OdometrySnapshot& pose) {
  const FramePoint transducer = RobotFrame(pose).to_odometry(r.x_m, r.y_m);
  return {transducer.x_m,
          transducer.y_m,
          pose.theta_rad + r.heading_rad,
          drawn_half_beam_rad(sonar),
          r.range_m,
          r.echo && r.range_m < sonar.max_range_m};
}

std::vector<MapReading> SonarMap::new_readings(const SonarSnapshot& sonar,
                                               const OdometrySnapshot& pose) {
  std::vector<MapReading> out;
  for (const SonarRange& r : sonar.readings) {
    if (!fresh_reading(r, config_.max_reading_age_s)) continue;
    if (!(r.range_m > 0) || !std::isfinite(r.range_m)) continue;
    if (!drawn_.take(r, sonar)) continue;
    out.push_back(reading_in_map(r, sonar, pose));
  }
  return out;
}

bool SonarMap::explaining_cell(double x_m, double y_m, double heading_rad, double half_beam_rad,
                               double range_m, int& cell_x, int& cell_y) const {
  const double reach = range_m + config_.explain_band_m;
  int x0, y0, x1, y1;
  if (!cell_of(std::max(x_m - reach, -config_.half_extent_m),
               std::max(y_m - reach, -config_.half_extent_m), x0, y0) ||
      !cell_of(std::min(x_m + reach, config_.half_extent_m - 1e-9),
               std::min(y_m + reach, config_.half_extent_m - 1e-9), x1, y1))
    return false;
  double best_off = INFINITY;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (!occupied(ix, iy)) continue;
      const double dx = x_of(ix) - x_m, dy = y_of(iy) - y_m;
      if (std::abs(std::hypot(dx, dy) - range_m) > config_.explain_band_m) continue;
      const double off = std::abs(std::remainder(std::atan2(dy, dx) - heading_rad, 2 * M_PI));
      if (off <= half_beam_rad && off < best_off) {
        best_off = off;
        cell_x = ix;
        cell_y = iy;
      }
    }
  }
  return best_off <= half_beam_rad;
}

std::optional<MapPoint> SonarMap::explanation(double x_m, double y_m, double heading_rad,
                                              double half_beam_rad, double range_m) const {
  int ix, iy;
  if (!explaining_cell(x_m, y_m, heading_rad, half_beam_rad, range_m, ix, iy)) return std::nullopt;
  return MapPoint{x_of(ix), y_of(iy)};
}

void SonarMap::draw_reading(double x_m, double y_m, double heading_rad, double half_beam_rad,
                            double range_m, bool echo) {
  const double free_to = std::min(echo ? range_m - config_.cell_m : range_m, config_.free_range_m);
  const bool mark_echo = echo && range_m <= config_.echo_range_m;
  const double reach = mark_echo ? range_m + config_.cell_m : free_to;
  if (!(reach > 0)) return;
  int x0, y0, x1, y1;
  // The cone's bounding box, clipped to the grid.
  const double lo_x = std::max(x_m - reach, -config_.half_extent_m);
  const double lo_y = std::max(y_m - reach, -config_.half_extent_m);
  const double hi_x = std::min(x_m + reach, config_.half_extent_m - 1e-9);
  const double hi_y = std::min(y_m + reach, config_.half_extent_m - 1e-9);
  if (!(lo_x <= hi_x && lo_y <= hi_y) || !cell_of(lo_x, lo_y, x0, y0) ||
      !cell_of(hi_x, hi_y, x1, y1))
    return;
  // An echo the map explains strengthens the cell that explains it, not the axis.
  bool mark_axis = mark_echo;
  int explained_x = 0, explained_y = 0;
  if (mark_echo && config_.explain_echoes &&
      explaining_cell(x_m, y_m, heading_rad, half_beam_rad, range_m, explained_x, explained_y)) {
    mark_axis = false;
    add(explained_x, explained_y, config_.echo_step);
  }
  const double half_cell = config_.cell_m / 2;
  // The echo's band is a cell and a half wide, so that an arc across the grid leaves no gaps.
  const double echo_band = 0.75 * config_.cell_m;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = x_of(ix) - x_m, dy = y_of(iy) - y_m;
      const double d = std::hypot(dx, dy);
      if (d > reach) continue;
      // A cell is in the cone when its centre is, or (near the apex) when it is within half a
      // cell of the axis.
      const double off = std::abs(std::remainder(std::atan2(dy, dx) - heading_rad, 2 * M_PI));
      const bool near_axis = d * std::sin(std::min(off, M_PI / 2)) <= half_cell;
      if (!(off <= half_beam_rad || near_axis)) continue;
      const bool arc_middle = off <= config_.echo_half_angle_rad || near_axis;
      if (mark_echo && arc_middle && std::abs(d - range_m) <= echo_band) {
        if (mark_axis) add(ix, iy, config_.echo_step);
      } else if (d < free_to)
        add(ix, iy, -config_.free_step);
    }
  }
}

}  // namespace pmesh::fuzzy
