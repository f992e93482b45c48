#include "sim_ode/free_space_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>
#include <utility>

#include "sim_ode/geometry2d.h"
#include "sim_ode/world_footprint.h"

namespace pmesh::sim {
namespace {

// Distance from a point to an oriented rectangle's footprint (0 inside).
double point_rect(double px, double py, const OrientedRect& r) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const double dx = px - r.cx, dy = py - r.cy;
  const double lx = std::abs(c * dx + s * dy) - r.half_x;
  const double ly = std::abs(-s * dx + c * dy) - r.half_y;
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
}

}  // namespace

FreeSpaceGrid::FreeSpaceGrid(const WorldSpec& spec, GridOptions options) : options_(options) {
  WorldFootprint footprint = world_footprint(spec);
  Bounds2D& bounds = footprint.bounds;
  bounds.grow(spec.start.x, spec.start.y);
  if (spec.goal) bounds.grow(spec.goal->x, spec.goal->y);
  min_x_ = bounds.min_x - 1;
  min_y_ = bounds.min_y - 1;
  nx_ = static_cast<int>(std::ceil((bounds.max_x + 1 - min_x_) / options_.cell_m));
  ny_ = static_cast<int>(std::ceil((bounds.max_y + 1 - min_y_) / options_.cell_m));
  free_.assign(static_cast<size_t>(nx_) * ny_, 1);
  const double r = options_.inflation_m;
  // Mark, per obstacle, only the cells of its inflated bounding box.
  auto mark = [&](double x0, double y0, double x1, double y1, auto&& dist) {
    const int ix0 = std::max(0, cell_x(x0 - r)), ix1 = std::min(nx_ - 1, cell_x(x1 + r));
    const int iy0 = std::max(0, cell_y(y0 - r)), iy1 = std::min(ny_ - 1, cell_y(y1 + r));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        if (dist(centre_x(ix), centre_y(iy)) <= r) free_[index(ix, iy)] = 0;
  };
  for (const OrientedRect& rect : footprint.boxes) {
    Bounds2D box;
    box.grow(rect);
    mark(box.min_x, box.min_y, box.max_x, box.max_y,
         [&](double x, double y) { return point_rect(x, y, rect); });
  }
  for (const CylinderSpec& c : spec.cylinders) {
    mark(c.x - c.radius, c.y - c.radius, c.x + c.radius, c.y + c.radius,
         [&](double x, double y) { return std::hypot(x - c.x, y - c.y) - c.radius; });
  }
}

int FreeSpaceGrid::cell_x(double x) const {
  return static_cast<int>(std::floor((x - min_x_) / options_.cell_m));
}
int FreeSpaceGrid::cell_y(double y) const {
  return static_cast<int>(std::floor((y - min_y_) / options_.cell_m));
}
bool FreeSpaceGrid::inside(double x, double y) const {
  const int ix = cell_x(x), iy = cell_y(y);
  return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_;
}
bool FreeSpaceGrid::free_at(double x, double y) const {
  return inside(x, y) && free_cell(cell_x(x), cell_y(y));
}

std::optional<double> FreeSpaceGrid::route_length(Point2D a, Point2D b) const {
  if (!free_at(a.x, a.y) || !free_at(b.x, b.y)) return std::nullopt;
  // Dijkstra over 8 neighbours (straight steps 1 cell, diagonal ones sqrt 2).
  const size_t goal = index(cell_x(b.x), cell_y(b.y));
  std::vector<float> dist(free_.size(), std::numeric_limits<float>::infinity());
  using Item = std::pair<float, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const size_t first = index(cell_x(a.x), cell_y(a.y));
  dist[first] = 0;
  queue.push({0.f, first});
  while (!queue.empty()) {
    const auto [d, at] = queue.top();
    queue.pop();
    if (d > dist[at]) continue;
    if (at == goal) return d * options_.cell_m;
    const int ix = static_cast<int>(at % nx_), iy = static_cast<int>(at / nx_);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = ix + dx, jy = iy + dy;
        if ((dx == 0 && dy == 0) || jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
        const size_t next = index(jx, jy);
        if (!free_[next]) continue;
        // A diagonal step must not cut the corner of a blocked cell.
        if (dx != 0 && dy != 0 && (!free_[index(ix + dx, iy)] || !free_[index(ix, iy + dy)]))
          continue;
        const float nd = d + ((dx != 0 && dy != 0) ? 1.41421356f : 1.f);
        if (nd < dist[next]) {
          dist[next] = nd;
          queue.push({nd, next});
        }
      }
  }
  return std::nullopt;
}

std::vector<bool> FreeSpaceGrid::reachable_from(Point2D from) const {
  std::vector<bool> seen(free_.size(), false);
  if (!free_at(from.x, from.y)) return seen;
  std::deque<size_t> queue{index(cell_x(from.x), cell_y(from.y))};
  seen[queue.front()] = true;
  while (!queue.empty()) {
    const size_t at = queue.front();
    queue.pop_front();
    const int ix = static_cast<int>(at % nx_), iy = static_cast<int>(at / nx_);
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : nb) {
      const int jx = ix + d[0], jy = iy + d[1];
      if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
      const size_t next = index(jx, jy);
      if (free_[next] && !seen[next]) {
        seen[next] = true;
        queue.push_back(next);
      }
    }
  }
  return seen;
}

}  // namespace pmesh::sim
