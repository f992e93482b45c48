#include "sim_ode/geometry2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pmesh::sim {
namespace {

TEST(Geometry2D, RectToRect) {
  const OrientedRect a{0, 0, 0.5, 0.5, 0};
  EXPECT_NEAR(distance(a, OrientedRect{2, 0, 0.5, 0.5, 0}), 1.0, 1e-9);
  EXPECT_NEAR(distance(a, OrientedRect{2, 2, 0.5, 0.5, 0}), std::hypot(1.0, 1.0), 1e-9);
  EXPECT_EQ(distance(a, OrientedRect{0.9, 0, 0.5, 0.5, 0}), 0.0);  // overlapping
  // A square turned 45 degrees, its corner pointing at `a`: corner at x = 2 - sqrt(0.5).
  EXPECT_NEAR(distance(a, OrientedRect{2, 0, 0.5, 0.5, std::numbers::pi / 4}), 1.5 - std::sqrt(0.5),
              1e-9);
}

TEST(Geometry2D, RectToCircle) {
  const OrientedRect r{0, 0, 1.0, 0.5, std::numbers::pi / 2};  // long along y after the turn
  EXPECT_NEAR(distance(r, Circle{0, 2, 0.5}), 0.5, 1e-9);
  EXPECT_NEAR(distance(r, Circle{2, 0, 0.5}), 1.0, 1e-9);
  EXPECT_EQ(distance(r, Circle{0, 0, 0.1}), 0.0);
}

TEST(Geometry2D, PointSegment) {
  EXPECT_NEAR(distance_point_segment({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distance_point_segment({3, 0}, {-1, 0}, {1, 0}), 2.0, 1e-12);
}

}  // namespace
}  // namespace pmesh::sim
