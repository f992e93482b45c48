// Planar geometry for judging runs: distances between the robot's footprint (an oriented
// rectangle) and obstacles' footprints (oriented rectangles and circles). Zero when they overlap.
#pragma once

#include <array>

namespace pmesh::sim {

struct Vec2 {
  double x = 0, y = 0;
};

struct OrientedRect {
  double cx = 0, cy = 0;  // centre
  double half_x = 0, half_y = 0;
  double yaw = 0;
  std::array<Vec2, 4> corners() const;  // counter-clockwise
};

struct Circle {
  double cx = 0, cy = 0, radius = 0;
};

double distance_point_segment(Vec2 p, Vec2 a, Vec2 b);
double distance(const OrientedRect& a, const OrientedRect& b);
double distance(const OrientedRect& r, const Circle& c);

}  // namespace pmesh::sim
