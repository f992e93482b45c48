#include "sim_ode/geometry2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pmesh::sim {
namespace {

double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
Vec2 sub(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}

// Separating-axis test for two convex quadrilaterals.
bool overlap(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Vec2 e = sub((*poly)[(i + 1) % 4], (*poly)[i]);
      const Vec2 axis{-e.y, e.x};
      double amin = std::numeric_limits<double>::max(), amax = -amin, bmin = amin, bmax = -amin;
      for (const Vec2& p : a) {
        amin = std::min(amin, dot(p, axis));
        amax = std::max(amax, dot(p, axis));
      }
      for (const Vec2& p : b) {
        bmin = std::min(bmin, dot(p, axis));
        bmax = std::max(bmax, dot(p, axis));
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

}  // namespace

std::array<Vec2, 4> OrientedRect::corners() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx[4] = {half_x, -half_x, -half_x, half_x};
  const double ly[4] = {half_y, half_y, -half_y, -half_y};
  std::array<Vec2, 4> out;
  for (int i = 0; i < 4; ++i)
    out[i] = {cx + c * lx[i] - s * ly[i], cy + s * lx[i] + c * ly[i]};
  return out;
}

double distance_point_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = sub(b, a);
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(sub(p, a), ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 q{a.x + t * ab.x, a.y + t * ab.y};
  return std::hypot(p.x - q.x, p.y - q.y);
}

double distance(const OrientedRect& a, const OrientedRect& b) {
  const auto ca = a.corners();
  const auto cb = b.corners();
  if (overlap(ca, cb)) return 0;
  // Two disjoint convex polygons are closest at a vertex of one and an edge of the other.
  double best = std::numeric_limits<double>::max();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, distance_point_segment(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, distance_point_segment(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
}

double distance(const OrientedRect& r, const Circle& c) {
  // The circle's centre in the rectangle's frame, then the distance to the box.
  const double co = std::cos(r.yaw), si = std::sin(r.yaw);
  const double dx = c.cx - r.cx, dy = c.cy - r.cy;
  const double lx = co * dx + si * dy, ly = -si * dx + co * dy;
  const double ox = std::max(std::abs(lx) - r.half_x, 0.0);
  const double oy = std::max(std::abs(ly) - r.half_y, 0.0);
  return std::max(std::hypot(ox, oy) - c.radius, 0.0);
}

}  // namespace pmesh::sim
