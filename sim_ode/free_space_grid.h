// FreeSpaceGrid: the static part of a world as an occupancy grid over its extent, every obstacle
// inflated by a clearance (a cell is free when its centre lies farther than `inflation` from
// every wall, box and cylinder footprint), with breadth-first search over it. With the inflation
// at the robot's half-width, a route of free cells is a way the robot's body fits through:
// the generator's validity check uses it (start to goal, Dijkstra), the benchmark its reachable
// free area (breadth-first).
// Moving obstacles are not in it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct GridOptions {
  double cell_m = 0.05;
  double inflation_m = 0.26;  // the P3-AT's half-width (0.2485 m) and a little
};

class FreeSpaceGrid {
 public:
  explicit FreeSpaceGrid(const WorldSpec& spec, GridOptions options = {});

  int width() const { return nx_; }
  int height() const { return ny_; }
  double cell() const { return options_.cell_m; }
  bool inside(double x, double y) const;
  bool free_at(double x, double y) const;
  bool free_cell(int ix, int iy) const { return free_[index(ix, iy)] != 0; }
  int cell_x(double x) const;
  int cell_y(double y) const;
  double centre_x(int ix) const { return min_x_ + (ix + 0.5) * options_.cell_m; }
  double centre_y(int iy) const { return min_y_ + (iy + 0.5) * options_.cell_m; }

  // Length in metres of the shortest 8-connected route of free cells from a to b (cell centres,
  // no diagonal step past a blocked cell's corner), or nullopt when there is none (or a or b is
  // not free).
  std::optional<double> route_length(Point2D a, Point2D b) const;
  // Every free cell reachable from `from` (true at its index ix + iy * width()).
  std::vector<bool> reachable_from(Point2D from) const;

 private:
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * nx_ + ix; }

  GridOptions options_;
  double min_x_ = 0, min_y_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<uint8_t> free_;
};

}  // namespace pmesh::sim
