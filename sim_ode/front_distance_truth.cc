#include "sim_ode/front_distance_truth.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim_ode/geometry2d.h"

namespace pmesh::sim {
namespace {

// Sutherland-Hodgman: keeps the part of a convex polygon where a*x + b*y <= c.
std::vector<Vec2> clip(const std::vector<Vec2>& poly, double a, double b, double c) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    const double fp = a * p.x + b * p.y - c, fq = a * q.x + b * q.y - c;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0) != (fq < 0) && fp != fq) {
      const double s = fp / (fp - fq);
      out.push_back({p.x + s * (q.x - p.x), p.y + s * (q.y - p.y)});
    }
  }
  return out;
}

// The least x of a disc inside the strip |y| <= w, x in [x0, x1]; nullopt when they miss.
std::optional<double> disc_in_region(double cx, double cy, double r, double w, double x0,
                                     double x1) {
  // The disc's chord at height y spans cx -+ sqrt(r^2 - (y - cy)^2): the leftmost point inside
  // the strip is at the y of the strip nearest the centre.
  const double y = std::clamp(cy, -w, w);
  const double dy = y - cy;
  if (dy * dy > r * r) return std::nullopt;
  const double half = std::sqrt(r * r - dy * dy);
  const double lo = cx - half, hi = cx + half;
  if (hi < x0 || lo > x1) return std::nullopt;
  return std::max(lo, x0);
}

}  // namespace

std::optional<double> true_front_distance(const WorldSpec& world, const Pose2D& robot,
                                          const FrontRegionSpec& region) {
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  auto to_robot = [&](double wx, double wy) {
    const double dx = wx - robot.x, dy = wy - robot.y;
    return Vec2{c * dx + s * dy, -s * dx + c * dy};
  };
  std::optional<double> best;
  auto take = [&](double x) {
    if (!best || x < *best) best = x;
  };
  for (const BoxSpec& b : world.boxes) {
    const OrientedRect rect{b.x, b.y, b.size_x / 2, b.size_y / 2, b.yaw};
    std::vector<Vec2> poly;
    for (const Vec2& corner : rect.corners())
      poly.push_back(to_robot(corner.x, corner.y));
    poly = clip(poly, 1, 0, region.max_range);
    poly = clip(poly, -1, 0, -region.min_forward);
    poly = clip(poly, 0, 1, region.half_width);
    poly = clip(poly, 0, -1, region.half_width);
    for (const Vec2& p : poly)
      take(p.x);
  }
  for (const CylinderSpec& cy : world.cylinders) {
    const Vec2 centre = to_robot(cy.x, cy.y);
    if (auto x = disc_in_region(centre.x, centre.y, cy.radius, region.half_width,
                                region.min_forward, region.max_range))
      take(*x);
  }
  return best;
}

}  // namespace pmesh::sim
