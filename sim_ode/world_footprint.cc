#include "sim_ode/world_footprint.h"

#include <algorithm>

namespace pmesh::sim {

void Bounds2D::grow(double x, double y) {
  min_x = std::min(min_x, x);
  max_x = std::max(max_x, x);
  min_y = std::min(min_y, y);
  max_y = std::max(max_y, y);
}

void Bounds2D::grow(const OrientedRect& rect) {
  for (const Vec2& c : rect.corners())
    grow(c.x, c.y);
}

WorldFootprint world_footprint(const WorldSpec& spec) {
  WorldFootprint f;
  f.boxes.reserve(spec.boxes.size());
  for (const BoxSpec& b : spec.boxes) {
    f.boxes.push_back({b.x, b.y, b.size_x / 2, b.size_y / 2, b.yaw});
    f.bounds.grow(f.boxes.back());
  }
  for (const CylinderSpec& c : spec.cylinders) {
    f.bounds.grow(c.x - c.radius, c.y - c.radius);
    f.bounds.grow(c.x + c.radius, c.y + c.radius);
  }
  return f;
}

}  // namespace pmesh::sim
