// TrajectoryPlotter: the top-down picture of a run (--trajectory-png): walls and obstacles, the
// true path and the odometry path (aligned to the start pose), collisions marked, start and end,
// and a scale bar. Written with OpenCV.
#pragma once

#include <string>
#include <vector>

#include "sim_ode/trajectory_recorder.h"
#include "sim_ode/truth_monitor.h"
#include "sim_ode/world_spec.h"

namespace pmesh::sim {

struct PlotOptions {
  double pixels_per_metre = 80;
  int max_size_px = 2400;  // longest side; the scale shrinks for big worlds
  double margin_m = 0.5;
};

// Writes the picture; throws std::runtime_error naming the file when it cannot.
void write_trajectory_png(const std::string& path, const WorldSpec& world,
                          const std::vector<TrajectorySample>& samples,
                          const std::vector<CollisionEvent>& collisions,
                          const PlotOptions& options = {});

}  // namespace pmesh::sim
