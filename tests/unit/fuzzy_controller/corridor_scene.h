// A small world for the goal-mode behaviours that meet movers (the crossing guard, giving way):
// a corridor along x, a walker going to and fro across it or coming down it, static posts, and
// the eight front sonars as the robot fires them, each cast as seven rays. No DDS.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "services/fuzzy_controller/sensor_snapshot.h"
#include "test_scans.h"

namespace pmesh::fuzzy::testing {

struct Disc {
  double x = 0, y = 0, r = 0.25;
};

// A corridor along x between y = -half and +half, an optional walker going to and fro across it
// on x = lane_x between y = -reach and +reach, and optional static discs.
struct Corridor {
  double half_m = 1.5;
  std::optional<double> lane_x_m;
  double reach_m = 1.14;
  double walker_mps = 0.5;
  double walker_phase_m = 0;  // where along its to-and-fro the walker starts
  std::vector<Disc> posts;
  std::optional<double> oncoming_from_x_m;  // a mover down the way, at oncoming_mps along x
  double oncoming_mps = -0.5;               // (> 0: going the robot's way, a trolley ahead)
  double oncoming_y_m = 0;                  // on this line across (0: the middle)

  std::optional<Disc> oncoming(double t_s) const {
    if (!oncoming_from_x_m) return std::nullopt;
    return Disc{*oncoming_from_x_m + oncoming_mps * t_s, oncoming_y_m, 0.25};
  }

  Disc walker(double t_s) const {
    const double span = 2 * reach_m;
    double s = std::fmod(walker_phase_m + walker_mps * t_s, 2 * span);
    if (s > span) s = 2 * span - s;
    return {*lane_x_m, -reach_m + s, 0.25};
  }

  // The nearest echo along a ray from (x, y) at heading h, up to 5 m.
  double cast(double x, double y, double h, double t_s) const {
    const double dx = std::cos(h), dy = std::sin(h);
    double best = 5.0;
    for (const double wall : {-half_m, half_m}) {
      if (std::abs(dy) < 1e-9) continue;
      const double t = (wall - y) / dy;
      if (t > 0) best = std::min(best, t);
    }
    std::vector<Disc> discs = posts;
    if (lane_x_m) discs.push_back(walker(t_s));
    if (const auto o = oncoming(t_s)) discs.push_back(*o);
    for (const Disc& d : discs) {
      const double fx = x - d.x, fy = y - d.y;
      const double b = fx * dx + fy * dy, c = fx * fx + fy * fy - d.r * d.r;
      const double disc = b * b - c;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0) best = std::min(best, t);
    }
    return best;
  }
};

struct Robot {
  double x = 0, y = 0, theta = 0, v = 0;
};

// The front ring as the robot fires it: one transducer every 40 ms, each every 320 ms; a scan at
// t_s carries every transducer's latest reading, aged.
class Sonars {
 public:
  SonarSnapshot sense(const Corridor& world, const Robot& robot, double t_s) {
    for (; next_s_ <= t_s; next_s_ += 0.04, next_ = (next_ + 1) % 8) {
      fired_s_[next_] = next_s_;
      range_[next_] = measure(world, robot, next_, next_s_);
    }
    SonarSnapshot s;
    s.stamp_ns = kNow + static_cast<int64_t>(t_s * 1e9);
    s.max_range_m = 5.0;
    s.beam_width_rad = 30 * M_PI / 180;
    for (int k = 0; k < 8; ++k) {
      if (fired_s_[k] < 0) continue;
      SonarRange r{k, range_[k], range_[k] < 5.0, t_s - fired_s_[k]};
      r.x_m = kPose[k][0];
      r.y_m = kPose[k][1];
      r.heading_rad = kPose[k][2] * M_PI / 180;
      s.readings.push_back(r);
    }
    return s;
  }

 private:
  static double measure(const Corridor& world, const Robot& robot, int k, double t_s) {
    const double c = std::cos(robot.theta), sn = std::sin(robot.theta);
    const double sx = robot.x + c * kPose[k][0] - sn * kPose[k][1];
    const double sy = robot.y + sn * kPose[k][0] + c * kPose[k][1];
    const double h = robot.theta + kPose[k][2] * M_PI / 180;
    double range = 5.0;
    for (int ray = -3; ray <= 3; ++ray)
      range = std::min(range, world.cast(sx, sy, h + ray * 5 * M_PI / 180, t_s));
    return range;
  }
  double next_s_ = 0;
  int next_ = 0;
  double fired_s_[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  double range_[8] = {};
};

// The body (508 x 497 mm) touches the disc.
inline bool touches(const Robot& robot, const Disc& d) {
  const double c = std::cos(robot.theta), sn = std::sin(robot.theta);
  const double lx = c * (d.x - robot.x) + sn * (d.y - robot.y);
  const double ly = -sn * (d.x - robot.x) + c * (d.y - robot.y);
  const double qx = std::max(std::abs(lx) - 0.254, 0.0), qy = std::max(std::abs(ly) - 0.2485, 0.0);
  return std::hypot(qx, qy) < d.r;
}

}  // namespace pmesh::fuzzy::testing
