#include "services/fuzzy_controller/route_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace pmesh::fuzzy {

namespace {

// The search window: a box of cells, with per-cell clearance (metres to the nearest obstacle
// cell, capped at comfort_m).
struct Window {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<float> clearance;
  bool contains(int ix, int iy) const { return ix >= x0 && iy >= y0 && ix < x0 + w && iy < y0 + h; }
  int at(int ix, int iy) const { return (iy - y0) * w + (ix - x0); }
};

Window make_window(const SonarMap& map, int ax, int ay, int bx, int by, double margin_m,
                   double comfort_m) {
  const int margin = static_cast<int>(std::ceil(margin_m / map.cell_m()));
  Window win;
  win.x0 = std::max(0, std::min(ax, bx) - margin);
  win.y0 = std::max(0, std::min(ay, by) - margin);
  const int x1 = std::min(map.size() - 1, std::max(ax, bx) + margin);
  const int y1 = std::min(map.size() - 1, std::max(ay, by) + margin);
  win.w = x1 - win.x0 + 1;
  win.h = y1 - win.y0 + 1;
  win.clearance.assign(static_cast<size_t>(win.w) * win.h, static_cast<float>(comfort_m));
  // Stamp a disc of radius comfort_m round every obstacle cell in or near the window.
  const int r = static_cast<int>(std::ceil(comfort_m / map.cell_m()));
  const int sx0 = std::max(0, win.x0 - r), sy0 = std::max(0, win.y0 - r);
  const int sx1 = std::min(map.size() - 1, x1 + r), sy1 = std::min(map.size() - 1, y1 + r);
  for (int oy = sy0; oy <= sy1; ++oy) {
    for (int ox = sx0; ox <= sx1; ++ox) {
      if (!map.occupied(ox, oy)) continue;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int ix = ox + dx, iy = oy + dy;
          if (!win.contains(ix, iy)) continue;
          const float d = static_cast<float>(std::hypot(dx, dy) * map.cell_m());
          float& c = win.clearance[win.at(ix, iy)];
          c = std::min(c, d);
        }
      }
    }
  }
  return win;
}

}  // namespace

Route plan_route(const SonarMap& map, RoutePoint from, RoutePoint to,
                 const RoutePlannerConfig& config) {
  Route route;
  int sx, sy, gx, gy;
  if (!map.cell_of(from.x_m, from.y_m, sx, sy) || !map.cell_of(to.x_m, to.y_m, gx, gy))
    return route;
  const double cell = map.cell_m();
  const Window win = make_window(map, sx, sy, gx, gy, config.margin_m,
                                 std::max(config.comfort_m, config.clearance_m));
  const double escape2 = config.escape_m * config.escape_m;
  const double slack2 = config.goal_slack_m * config.goal_slack_m;
  auto sq = [](double v) { return v * v; };
  auto free = [&](int ix, int iy) {
    if (map.occupied(ix, iy)) return false;
    if (win.clearance[win.at(ix, iy)] >= config.clearance_m) return true;
    return sq((ix - sx) * cell) + sq((iy - sy) * cell) <= escape2;
  };
  auto passable = [&](int ix, int iy) { return config.wall_cost > 0 || free(ix, iy); };
  auto at_goal = [&](int ix, int iy) {
    return sq((ix - gx) * cell) + sq((iy - gy) * cell) <= slack2;
  };
  auto step_cost = [&](int ix, int iy, double length) {
    const double clear = win.clearance[win.at(ix, iy)];
    const double tight = std::max(0.0, (config.comfort_m - clear) / config.comfort_m);
    const double through_wall = free(ix, iy) ? 1 : config.wall_cost;
    return length * (1 + config.comfort_cost * tight) * through_wall;
  };
  auto heuristic = [&](int ix, int iy) { return std::hypot(ix - gx, iy - gy) * cell; };

  const size_t n = static_cast<size_t>(win.w) * win.h;
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, int>;  // (cost + heuristic, window index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const int start = win.at(sx, sy);
  cost[start] = 0;
  open.push({heuristic(sx, sy), start});
  int reached = -1;
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    ++route.expanded;
    const int ix = win.x0 + i % win.w, iy = win.y0 + i / win.w;
    if (at_goal(ix, iy)) {
      reached = i;
      break;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = ix + dx, ny = iy + dy;
        if (!win.contains(nx, ny) || !passable(nx, ny)) continue;
        // No corner cutting between two impassable cells.
        if (dx != 0 && dy != 0 && (!passable(ix + dx, iy) || !passable(ix, iy + dy))) continue;
        const int j = win.at(nx, ny);
        const double c = cost[i] + step_cost(nx, ny, (dx != 0 && dy != 0 ? M_SQRT2 : 1) * cell);
        if (c < cost[j]) {
          cost[j] = c;
          parent[j] = i;
          open.push({c + heuristic(nx, ny), j});
        }
      }
    }
  }
  if (reached < 0) return route;
  route.found = true;
  for (int i = reached; i >= 0; i = parent[i])
    route.points.push_back({map.x_of(win.x0 + i % win.w), map.y_of(win.y0 + i / win.w)});
  std::reverse(route.points.begin(), route.points.end());
  for (size_t k = 1; k < route.points.size(); ++k)
    route.length_m += std::hypot(route.points[k].x_m - route.points[k - 1].x_m,
                                 route.points[k].y_m - route.points[k - 1].y_m);
  return route;
}

}  // namespace pmesh::fuzzy
