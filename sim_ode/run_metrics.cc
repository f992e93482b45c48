#include "sim_ode/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pmesh::sim {
namespace {

// Whether segment p1-p2 crosses segment q1-q2 (proper or touching).
bool crosses(Point2D p1, Point2D p2, Point2D q1, Point2D q2) {
  auto cross = [](Point2D o, Point2D a, Point2D b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  const double d1 = cross(q1, q2, p1), d2 = cross(q1, q2, p2);
  const double d3 = cross(p1, p2, q1), d4 = cross(p1, p2, q2);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != d2 && d3 != d4;
}

double stuck_time(const std::vector<TrajectorySample>& s, const MetricsOptions& o) {
  if (s.empty()) return 0;
  const double end = s.back().time_s;
  // The stuck windows, merged as they are found (they come in time order).
  double total = 0, open_from = -1, open_to = -1;
  size_t j = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double t0 = s[i].time_s;
    if (t0 + o.stuck_window_s > end + 1e-9) break;
    bool progressed = false;
    for (j = i; j < s.size() && s[j].time_s <= t0 + o.stuck_window_s + 1e-9; ++j) {
      if (std::hypot(s[j].truth.x - s[i].truth.x, s[j].truth.y - s[i].truth.y) >=
          o.stuck_progress_m) {
        progressed = true;
        break;
      }
    }
    if (progressed) continue;
    const double t1 = t0 + o.stuck_window_s;
    if (open_to >= t0) {
      open_to = std::max(open_to, t1);
    } else {
      if (open_to > open_from) total += open_to - open_from;
      open_from = t0;
      open_to = t1;
    }
  }
  if (open_to > open_from) total += open_to - open_from;
  return total;
}

double visited_share(const WorldSpec& world, const std::vector<TrajectorySample>& s,
                     const MetricsOptions& o) {
  if (s.empty()) return 0;
  const FreeSpaceGrid grid(world, o.grid);
  const std::vector<bool> reachable = grid.reachable_from({s.front().truth.x, s.front().truth.y});
  std::vector<bool> visited(reachable.size(), false);
  const int r = static_cast<int>(std::ceil(o.coverage_radius_m / grid.cell()));
  for (const TrajectorySample& t : s) {
    const int cx = grid.cell_x(t.truth.x), cy = grid.cell_y(t.truth.y);
    for (int iy = std::max(0, cy - r); iy <= std::min(grid.height() - 1, cy + r); ++iy)
      for (int ix = std::max(0, cx - r); ix <= std::min(grid.width() - 1, cx + r); ++ix)
        if (std::hypot(grid.centre_x(ix) - t.truth.x, grid.centre_y(iy) - t.truth.y) <=
            o.coverage_radius_m)
          visited[ix + static_cast<size_t>(iy) * grid.width()] = true;
  }
  size_t free = 0, seen = 0;
  for (size_t i = 0; i < reachable.size(); ++i) {
    if (!reachable[i]) continue;
    ++free;
    if (visited[i]) ++seen;
  }
  return free ? static_cast<double>(seen) / free : 0;
}

}  // namespace

RunMetrics compute_run_metrics(const WorldSpec& world, const std::vector<TrajectorySample>& s,
                               const MetricsOptions& o) {
  RunMetrics m;
  m.doors = static_cast<int>(world.doors.size());
  m.has_goal = world.goal.has_value();
  if (s.empty()) return m;
  m.duration_s = s.back().time_s - s.front().time_s;
  m.static_collisions = s.back().extras.static_collisions;
  m.moving_collisions = s.back().extras.moving_collisions;
  m.min_clearance_m = s.front().extras.clearance;
  std::vector<double> speeds;
  double clear_distance = 0;
  std::vector<int> door_crossed(world.doors.size(), 0);
  for (size_t i = 0; i < s.size(); ++i) {
    m.min_clearance_m = std::min(m.min_clearance_m, s[i].extras.clearance);
    if (m.has_goal && m.time_to_goal_s < 0 &&
        std::hypot(s[i].truth.x - world.goal->x, s[i].truth.y - world.goal->y) <= o.goal_radius_m)
      m.time_to_goal_s = s[i].time_s - s.front().time_s;
    if (i == 0) continue;
    const double dt = s[i].time_s - s[i - 1].time_s;
    const double d = std::hypot(s[i].truth.x - s[i - 1].truth.x, s[i].truth.y - s[i - 1].truth.y);
    m.distance_m += d;
    if (dt > 0) speeds.push_back(d / dt);
    const TruthExtras& e = s[i - 1].extras;
    const bool clear = e.clearance >= o.clear_clearance_m &&
                       (e.front_distance < 0 || e.front_distance >= o.clear_front_m);
    if (dt > 0 && clear) {
      m.clear_time_s += dt;
      clear_distance += d;
    }
    for (size_t k = 0; k < world.doors.size(); ++k) {
      if (crosses({s[i - 1].truth.x, s[i - 1].truth.y}, {s[i].truth.x, s[i].truth.y},
                  world.doors[k].a, world.doors[k].b))
        ++door_crossed[k];
    }
  }
  if (m.duration_s > 0) m.mean_speed_mps = m.distance_m / m.duration_s;
  if (!speeds.empty()) {
    std::sort(speeds.begin(), speeds.end());
    const size_t k =
        std::min(speeds.size() - 1, static_cast<size_t>(std::ceil(0.95 * speeds.size())) - 1);
    m.p95_speed_mps = speeds[k];
  }
  if (m.clear_time_s > 0) m.clear_mean_speed_mps = clear_distance / m.clear_time_s;
  m.stuck_s = stuck_time(s, o);
  m.stuck_share = m.duration_s > 0 ? m.stuck_s / m.duration_s : 0;
  m.visited_share = visited_share(world, s, o);
  for (size_t k = 0; k < door_crossed.size(); ++k) {
    const DoorSpec& d = world.doors[k];
    const bool wide = std::hypot(d.b.x - d.a.x, d.b.y - d.a.y) >= o.wide_door_m - 1e-6;
    m.door_crossings += door_crossed[k];
    if (wide) ++m.wide_doors;
    if (door_crossed[k] > 0) {
      ++m.doors_passed;
      if (wide) ++m.wide_doors_passed;
    }
  }
  if (m.has_goal) {
    m.goal_reached = m.time_to_goal_s >= 0;
    m.final_goal_distance_m =
        std::hypot(s.back().truth.x - world.goal->x, s.back().truth.y - world.goal->y);
  }
  return m;
}

std::string metrics_json(const RunMetrics& m) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "{\"duration_s\": %.2f, \"static_collisions\": %u, \"moving_collisions\": %u, "
                "\"min_clearance_m\": %.3f, \"mean_speed_mps\": %.3f, \"p95_speed_mps\": %.3f, "
                "\"clear_mean_speed_mps\": %.3f, \"clear_time_s\": %.1f, \"distance_m\": %.2f, "
                "\"stuck_s\": %.1f, \"stuck_share\": %.3f, \"visited_share\": %.3f, \"doors\": %d, "
                "\"doors_passed\": %d, \"door_crossings\": %d, \"wide_doors\": %d, "
                "\"wide_doors_passed\": %d, "
                "\"has_goal\": %s, \"goal_reached\": %s, "
                "\"time_to_goal_s\": %.1f, \"final_goal_distance_m\": %.2f}",
                m.duration_s, m.static_collisions, m.moving_collisions, m.min_clearance_m,
                m.mean_speed_mps, m.p95_speed_mps, m.clear_mean_speed_mps, m.clear_time_s,
                m.distance_m, m.stuck_s, m.stuck_share, m.visited_share, m.doors, m.doors_passed,
                m.door_crossings, m.wide_doors, m.wide_doors_passed, m.has_goal ? "true" : "false",
                m.goal_reached ? "true" : "false", m.time_to_goal_s, m.final_goal_distance_m);
  return text;
}

}  // namespace pmesh::sim
